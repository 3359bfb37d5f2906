#include "report/report_files.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <tuple>

#include "dynav/input_error.h"
#include "dynav/planner_registry.h"
#include "report_test_data.h"

namespace dynav {
namespace {

using testing::TableOneRecords;
using testing::TableOneWorld;

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The InputError that parsing text throws, or fails the test.
InputError ParseError(const std::string& text) {
  try {
    ParseRunsCsv(text, "shard/runs.csv");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return InputError("", "");
}

constexpr char kHeader[] =
    "world,planner,run,seed,outcome,crashed,iterations,moves,ticks,distance,min_clearance,"
    "crash_time,repulsion_ticks,hit,spl,ticks_to_goal";

TEST(RunsCsvTest, HeaderSortedRowsAndNumberFormat) {
  std::vector<RunRecord> records = TableOneRecords();
  records[0].distance = 1.0 / 3.0;
  records[0].min_clearance = std::numeric_limits<double>::infinity();
  std::reverse(records.begin(), records.end());
  const std::vector<std::string> lines = Lines(FormatRunsCsv(records));
  ASSERT_EQ(lines.size(), 41u);
  EXPECT_EQ(lines[0], kHeader);
  EXPECT_EQ(lines[1], "table1,A,0,1000003,crashed,1,75,74,75,0.3333333333,inf,74.375,0,0,0,-1");
  EXPECT_EQ(lines[2], "table1,A,1,2000006,reached,0,99,97,97,137.1787,0.26,-1,0,,0,97");
  EXPECT_EQ(lines[21].substr(0, 11), "table1,B,0,");
  EXPECT_EQ(lines[40].substr(0, 12), "table1,B,19,");
}

TEST(RunsCsvTest, SortsRunsNumericallyAndPlannersByName) {
  std::vector<RunRecord> records;
  for (const char* planner : {"B", "A10", "A"}) {
    for (int run : {10, 2, 1}) records.push_back(testing::MakeRecord(planner, run, {5, 1.0, 0}));
  }
  std::vector<std::string> keys;
  for (const RunRecord& r : ParseRunsCsv(FormatRunsCsv(records), "x"))
    keys.push_back(r.planner + "/" + std::to_string(r.run));
  EXPECT_EQ(keys, (std::vector<std::string>{"A/1", "A/2", "A/10", "A10/1", "A10/2", "A10/10", "B/1",
                                            "B/2", "B/10"}));
}

TEST(RunsCsvTest, ByteIdenticalWhateverTheInputOrder) {
  std::vector<RunRecord> shuffled = TableOneRecords();
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(3));
  EXPECT_EQ(FormatRunsCsv(shuffled), FormatRunsCsv(TableOneRecords()));
  EXPECT_EQ(FormatTimingsCsv(shuffled), FormatTimingsCsv(TableOneRecords()));
}

TEST(RunsCsvTest, RoundTrip) {
  std::vector<RunRecord> records = TableOneRecords();
  records[3].min_clearance = std::numeric_limits<double>::infinity();
  records[4].outcome = Outcome::kTimeout;
  records[5].world = "odd, \"quoted\" name";
  records[6].seed = std::numeric_limits<std::uint64_t>::max();
  const std::string text = FormatRunsCsv(records);
  const std::vector<RunRecord> parsed = ParseRunsCsv(text, "runs.csv");
  EXPECT_EQ(FormatRunsCsv(parsed), text);
  std::vector<RunRecord> sorted = records;
  SortRecords(&sorted);
  ASSERT_EQ(parsed.size(), sorted.size());
  for (size_t i = 0; i < parsed.size(); ++i) {
    EXPECT_EQ(parsed[i].world, sorted[i].world);
    EXPECT_EQ(parsed[i].planner, sorted[i].planner);
    EXPECT_EQ(parsed[i].run, sorted[i].run);
    EXPECT_EQ(parsed[i].seed, sorted[i].seed);
    EXPECT_EQ(parsed[i].outcome, sorted[i].outcome);
    EXPECT_EQ(parsed[i].iterations, sorted[i].iterations);
    EXPECT_EQ(parsed[i].distance, sorted[i].distance);  // 4 decimals survive %.10g exactly
    // %.10g keeps 10 significant digits (inf stays inf).
    const double clearance = sorted[i].min_clearance;
    EXPECT_TRUE(parsed[i].min_clearance == clearance ||
                std::abs(parsed[i].min_clearance - clearance) <= 1e-9 * std::abs(clearance));
    EXPECT_EQ(parsed[i].crash_time, sorted[i].crash_time);
    EXPECT_EQ(CounterValue(parsed[i], "repulsion_ticks"), CounterValue(sorted[i], "repulsion_ticks"));
    EXPECT_EQ(parsed[i].hit, sorted[i].hit);
  }
}

TEST(RunsCsvTest, InvalidRunsRoundTrip) {
  std::vector<RunRecord> records = TableOneRecords();
  records[1] = testing::AsInvalid(records[1], 12);
  const std::string text = FormatRunsCsv(records);
  const std::vector<std::string> lines = Lines(text);
  EXPECT_EQ(lines[2], "table1,A,1,2000006,invalid,0,13,12,13,12,0.26,-1,0,,0,-1");
  const std::vector<RunRecord> parsed = ParseRunsCsv(text, "runs.csv");
  EXPECT_EQ(parsed[1].outcome, Outcome::kInvalid);
  EXPECT_EQ(parsed[1].crashed, 0);
  EXPECT_EQ(FormatRunsCsv(parsed), text);
  Outcome outcome = Outcome::kReached;
  ASSERT_TRUE(ParseOutcome("invalid", &outcome));
  EXPECT_EQ(outcome, Outcome::kInvalid);
  EXPECT_STREQ(OutcomeName(outcome), "invalid");
  // crashed and hit stay the crash's alone.
  const std::string error =
      ParseError(std::string(kHeader) + "\nw,A,0,1,invalid,1,13,12,13,12,inf,-1,0,,0,-1\n").what();
  EXPECT_NE(error.find("crashed must be 1 exactly when outcome is crashed"), std::string::npos) << error;
}

// Bit for bit, so that -0 and 0 differ and inf equals inf.
bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// AsStoredInRunsCsv is the text round trip it replaces: for many records
// with floats of every magnitude (the paper's 4 decimals, 10 digits and
// beyond, halfway cases, -0, inf), ParseRunsCsv(FormatRunsCsv) gives the
// same records, float for float.
TEST(RunsCsvTest, AsStoredInRunsCsvIsTheTextRoundTrip) {
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> mantissa(0.0, 1.0);
  std::uniform_int_distribution<int> exponent(-12, 12);
  std::uniform_int_distribution<int> kind(0, 5);
  auto number = [&]() {
    switch (kind(rng)) {
      case 0:  // the 4 decimals of a distance
        return std::round(mantissa(rng) * 2e6) / 1e4;
      case 1:  // exactly 10 significant digits and a half: a rounding tie in decimal
        return (std::floor(mantissa(rng) * 1e10) + 0.5) / 1e6;
      case 2:
        return mantissa(rng) * std::pow(10.0, exponent(rng));
      case 3:
        return -mantissa(rng) * std::pow(10.0, exponent(rng));
      case 4:
        return std::uniform_int_distribution<int>(0, 2)(rng) == 0 ? -0.0 : 1.0 / 3.0;
      default:
        return std::numeric_limits<double>::infinity();
    }
  };
  std::vector<RunRecord> records;
  for (int i = 0; i < 5000; ++i) {
    RunRecord r;
    r.world = i % 7 == 0 ? "odd, \"quoted\" name" : "w" + std::to_string(i % 3);
    r.planner = i % 2 == 0 ? "A" : "B";
    r.run = i;
    r.seed = rng();
    r.outcome = static_cast<Outcome>(i % 3);
    r.crashed = r.outcome == Outcome::kCrashed ? 1 : 0;
    r.hit = r.outcome == Outcome::kCrashed ? (i % 2 == 0 ? RunRecord::kHitStatic : i % 11) : RunRecord::kHitNone;
    r.iterations = i % 500;
    r.moves = i % 400;
    r.ticks = i % 450;
    r.distance = number();
    r.min_clearance = number();
    r.crash_time = number();
    r.counters = {{"repulsion_ticks", i % 13}};
    r.spl = std::min(1.0, std::abs(number()));
    if (std::isinf(r.spl)) r.spl = 1.0;
    r.plan_us_mean = 1.5 * i;
    r.plan_us_max = 3.25 * i;
    records.push_back(r);
  }
  std::shuffle(records.begin(), records.end(), rng);
  const std::vector<RunRecord> parsed = ParseRunsCsv(FormatRunsCsv(records), "runs.csv");
  const std::vector<RunRecord> stored = AsStoredInRunsCsv(records);
  ASSERT_EQ(stored.size(), parsed.size());
  for (size_t i = 0; i < parsed.size(); ++i) {
    const RunRecord& a = stored[i];
    const RunRecord& b = parsed[i];
    EXPECT_EQ(std::tie(a.world, a.planner, a.run, a.seed, a.outcome, a.crashed, a.iterations, a.moves,
                       a.ticks, a.counters, a.hit),
              std::tie(b.world, b.planner, b.run, b.seed, b.outcome, b.crashed, b.iterations, b.moves,
                       b.ticks, b.counters, b.hit)) << i;
    for (auto field : {&RunRecord::distance, &RunRecord::min_clearance, &RunRecord::crash_time, &RunRecord::spl})
      EXPECT_TRUE(SameBits(a.*field, b.*field)) << i << ": " << a.*field << " vs " << b.*field;
    // runs.csv has no timings: the function keeps them (the reader leaves 0).
    EXPECT_EQ(a.plan_us_mean, 1.5 * a.run);
    EXPECT_EQ(a.plan_us_max, 3.25 * a.run);
  }
  // The floats were rounded at all (10 digits of 1/3, not 17).
  EXPECT_EQ(AsStoredInRunsCsv(RunRecord{}).min_clearance, std::numeric_limits<double>::infinity());
  RunRecord third;
  third.distance = 1.0 / 3.0;
  EXPECT_EQ(AsStoredInRunsCsv(third).distance, 0.3333333333);
}

TEST(RunsCsvTest, MalformedRowsNameFileLineAndColumn) {
  const std::string good = "w,A,0,1,reached,0,99,97,97,137.1787,inf,-1,0,,0,97\n";
  struct Case {
    std::string row;
    int column;
    std::string says;
  };
  for (const Case& c : {
           Case{"w,A,1,1,reached,0,99,97,97,137.1787,inf,-1,0,0,97\n", 1, "expected 16 fields, found 15"},
           Case{"w,A,x,1,reached,0,99,97,97,137.1787,inf,-1,0,,0,97\n", 5, "column 'run'"},
           Case{"w,A,-1,1,reached,0,99,97,97,137.1787,inf,-1,0,,0,97\n", 5, "column 'run'"},
           Case{"w,A,1,1,arrived,0,99,97,97,137.1787,inf,-1,0,,0,97\n", 9, "column 'outcome'"},
           Case{"w,A,1,1,reached,1,99,97,97,137.1787,inf,-1,0,,0,97\n", 17, "column 'crashed'"},
           Case{"w,A,1,1,reached,0,99,97,97,13x,inf,-1,0,,0,97\n", 28, "column 'distance'"},
           Case{"w,A,1,1,reached,0,99,97,97,1,nan,-1,0,,0,97\n", 30, "column 'min_clearance'"},
           Case{"w,,1,1,reached,0,99,97,97,1,inf,-1,0,,0,97\n", 3, "column 'planner'"},
           Case{"w,A,1,-5,reached,0,99,97,97,1,inf,-1,0,,0,97\n", 7, "column 'seed'"},
           Case{"\"w,A,1,1,reached,0,99,97,97,1,inf,-1,0,,0,97\n", 1, "unterminated"},
           Case{"\n", 1, "expected 16 fields, found 1"},
           Case{"w,A,0,1,reached,0,99,97,97,137.1787,inf,-1,0,,0,97\n", 1, "duplicate row"},
           Case{"w,A,1,1,reached,0,99,97,97,1,inf,-1,0,static,0,97\n", 39, "column 'hit'"},
           Case{"w,A,1,1,crashed,1,99,97,97,1,0,5.5,0,,0,-1\n", 38, "column 'hit'"},
           Case{"w,A,1,1,crashed,1,99,97,97,1,0,5.5,0,x,0,-1\n", 38, "column 'hit'"},
           Case{"w,A,1,1,reached,0,99,97,97,1,inf,-1,0,,1.5,97\n", 40, "spl must lie in [0, 1]"},
           Case{"w,A,1,1,reached,0,99,97,97,1,inf,-1,0,,0.5,96\n", 44, "ticks_to_goal must be ticks"},
       }) {
    const InputError e = ParseError(std::string(kHeader) + "\n" + good + c.row);
    EXPECT_EQ(e.file(), "shard/runs.csv");
    EXPECT_EQ(e.line(), 3) << c.row;
    EXPECT_EQ(e.column(), c.column) << c.row;
    EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("shard/runs.csv:3:", 0), 0u) << e.what();
  }
}

TEST(RunsCsvTest, WrongHeaderIsLineOne) {
  EXPECT_EQ(ParseError("world,planner,run\nw,A,0\n").line(), 1);
  EXPECT_EQ(ParseError("").line(), 1);
  EXPECT_TRUE(ParseRunsCsv(std::string(kHeader) + "\r\n", "x").empty());  // CRLF tolerated
}

// The counter columns sit between crash_time and hit, one per counter any
// record has, by name; a planner without one writes 0 there.
TEST(RunsCsvTest, CounterColumnsAreEveryRecordsCountersByName) {
  RunRecord a;
  a.world = "w";
  a.planner = "A";
  RunRecord x = a;
  x.planner = "X";
  x.counters = {{"zeta_count", 5}, {"alpha_count", 2}};
  const std::string none = FormatRunsCsv({a});
  EXPECT_EQ(Lines(none)[0],
            "world,planner,run,seed,outcome,crashed,iterations,moves,ticks,distance,min_clearance,crash_time,"
            "hit,spl,ticks_to_goal");
  const std::vector<std::string> both = Lines(FormatRunsCsv({x, a}));
  EXPECT_EQ(both[0],
            "world,planner,run,seed,outcome,crashed,iterations,moves,ticks,distance,min_clearance,crash_time,"
            "alpha_count,zeta_count,hit,spl,ticks_to_goal");
  EXPECT_EQ(both[1], "w,A,0,0,timeout,0,0,0,0,0,inf,-1,0,0,,0,-1");
  EXPECT_EQ(both[2], "w,X,0,0,timeout,0,0,0,0,0,inf,-1,2,5,,0,-1");
  // Read back, every record has every column.
  const std::vector<RunRecord> parsed = ParseRunsCsv(FormatRunsCsv({x, a}), "runs.csv");
  ASSERT_EQ(parsed.size(), 2u);
  EXPECT_EQ(parsed[0].counters, (std::vector<std::pair<std::string, long long>>{{"alpha_count", 0}, {"zeta_count", 0}}));
  EXPECT_EQ(CounterValue(parsed[1], "zeta_count"), 5);
  EXPECT_EQ(FormatRunsCsv(parsed), FormatRunsCsv({x, a}));
}

TEST(RunsCsvTest, MotionColumnsFollowTheCountersOnlyForContinuousRobots) {
  RunRecord a;
  a.world = "w";
  a.planner = "A";
  a.counters = {{"zeta_count", 5}};
  EXPECT_EQ(FormatRunsCsv({a}).find("jerk"), std::string::npos);  // a grid robot's record
  a.has_motion = true;
  a.mean_abs_jerk = 0.125;
  a.angular_effort = 1.0 / 3.0;
  const std::vector<std::string> lines = Lines(FormatRunsCsv({a}));
  EXPECT_EQ(lines[0],
            "world,planner,run,seed,outcome,crashed,iterations,moves,ticks,distance,min_clearance,crash_time,"
            "zeta_count,mean_abs_jerk,angular_effort,hit,spl,ticks_to_goal");
  EXPECT_EQ(lines[1], "w,A,0,0,timeout,0,0,0,0,0,inf,-1,5,0.125,0.3333333333,,0,-1");
  const std::vector<RunRecord> parsed = ParseRunsCsv(FormatRunsCsv({a}), "runs.csv");
  ASSERT_EQ(parsed.size(), 1u);
  EXPECT_TRUE(parsed[0].has_motion);
  EXPECT_EQ(parsed[0].mean_abs_jerk, 0.125);
  EXPECT_EQ(parsed[0].angular_effort, AsStoredInRunsCsv(a).angular_effort);
  EXPECT_EQ(parsed[0].counters, a.counters);  // the motion columns are not counters
  EXPECT_EQ(FormatRunsCsv(parsed), FormatRunsCsv({a}));
  // Negative jerk or effort is no measurement.
  std::string bad = FormatRunsCsv({a});
  bad.replace(bad.find("0.125"), 5, "-0.125");
  EXPECT_EQ(ParseError(bad).line(), 2);
  // A planner may not declare a counter of that name.
  EXPECT_FALSE(IsCounterName("mean_abs_jerk"));
}

TEST(RunsCsvTest, CounterColumnsMustBeSnakeCaseAndUnique) {
  const std::string head =
      "world,planner,run,seed,outcome,crashed,iterations,moves,ticks,distance,min_clearance,crash_time,";
  for (const char* counters : {"Bad,", "a b,", "x,x,", "distance,", "hit,hit,"}) {
    const InputError e = ParseError(head + counters + "hit,spl,ticks_to_goal\n");
    EXPECT_EQ(e.line(), 1) << counters;
    EXPECT_NE(std::string(e.what()).find("[counters,]"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(ParseRunsCsv(head + "a1_b,hit,spl,ticks_to_goal\n", "x").empty());
}

TEST(TimingsCsvTest, FormatsAndFillsMatchingRecords) {
  const std::string text = FormatTimingsCsv(TableOneRecords());
  EXPECT_EQ(Lines(text)[0], "planner,run,plan_us_mean,plan_us_max");
  EXPECT_EQ(Lines(text)[1], "A,0,12.5,40");
  std::vector<RunRecord> records = ParseRunsCsv(FormatRunsCsv(TableOneRecords()), "r");
  ParseTimingsCsv(text, "t", &records);
  EXPECT_EQ(records[21].plan_us_mean, 13.5);  // B, run 1
  EXPECT_EQ(records[21].plan_us_max, 41.0);
  try {
    ParseTimingsCsv("planner,run,plan_us_mean,plan_us_max\nA,0,1,2\nC,0,1,2\n", "t.csv", &records);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
  }
}

TEST(SummaryMarkdownTest, PaperStyleTableWithMeanRow) {
  const WorldDef world = TableOneWorld();
  const std::string md =
      FormatSummaryMarkdown(world, Summarize(world, TableOneRecords()), TableOneRecords());
  const std::vector<std::string> lines = Lines(md);
  const auto has = [&](const std::string& line) {
    return std::find(lines.begin(), lines.end(), line) != lines.end();
  };
  EXPECT_EQ(lines[0], "# dynav summary: table1");
  EXPECT_TRUE(
      has("| Simulation_No | A_Iterations | A_Distance | A_Crashed | B_Iterations | "
          "B_Distance | B_Crashed |"));
  EXPECT_TRUE(has("| 1 | 75 | 98.0244 | 1 | 126 | 165.8356 | 0 |"));
  EXPECT_TRUE(has("| 14 | 67 | 91.2670 | 1 | 176 | 217.4924 | 0 |"));
  // The paper's own MEAN/AVERAGE row of Table I.
  EXPECT_TRUE(has("| MEAN/AVERAGE | 81.6 | 106.6925 | 0.5 | 131.35 | 174.6321 | 0.05 |"));
  EXPECT_TRUE(
      has("| A | 20 | 10 | 10 | 0 | 0 | 0.5000 [0.2993, 0.7007] | 81.60 ± 40.46 | "
          "106.6925 ± 45.9078 | 113.20 ± 28.33 | 145.7040 ± 16.6474 | 0.1730 ± 0.1820 | "
          "0.00 |"));
  EXPECT_TRUE(has("- A vs B: 20 paired runs; only A crashed in 9, only B in 0; p = 0.003906"));
  EXPECT_TRUE(
      has("| B | 0.0500 | 0.0500 | [0.0089, 0.2361] | yes | 131.35 | 131.35 | "
          "174.6321 | 174.6321 |"));
  EXPECT_EQ(md.find("are listed"), std::string::npos);
}

TEST(SummaryMarkdownTest, CutsLongTablesAndOmitsMissingReference) {
  WorldDef world = TableOneWorld();
  world.reference = {};
  std::vector<RunRecord> records;
  for (int run = 0; run < 150; ++run)
    records.push_back(testing::MakeRecord("A", run, {run, 1.5, run % 2}));
  const std::string md = FormatSummaryMarkdown(world, Summarize(world, records), records);
  EXPECT_NE(md.find("| 100 | 99 | 1.5000 | 1 |\n"), std::string::npos);
  EXPECT_EQ(md.find("| 101 |"), std::string::npos);
  EXPECT_NE(md.find("| MEAN/AVERAGE | 74.5 | 1.5000 | 0.5 |"), std::string::npos);  // all 150
  EXPECT_NE(md.find("The first 100 of 150 runs are listed"), std::string::npos);
  EXPECT_EQ(md.find("Paper vs dynav"), std::string::npos);
  EXPECT_EQ(md.find("McNemar"), std::string::npos);  // one planner, no pairs
}

// Runs python3 on the JSON and returns what the script prints.
std::string RunPython(const std::string& json, const std::string& script) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("dynav_summary_" + std::to_string(::getpid()) + ".json"))
                               .string();
  std::ofstream(path) << json;
  const std::string command = "python3 -c '" + script + "' < " + path;
  std::string out;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    char buffer[512];
    while (fgets(buffer, sizeof buffer, pipe)) out += buffer;
    pclose(pipe);
  }
  std::filesystem::remove(path);
  return out;
}

TEST(SummaryFilesTest, MotionMetricsOverReachedRunsOnlyWithAContinuousRobot) {
  const WorldDef world = TableOneWorld();
  std::vector<RunRecord> records = TableOneRecords();
  const std::string plain = FormatSummaryJson(world, Summarize(world, records));
  EXPECT_EQ(plain.find("jerk"), std::string::npos);
  // Jerk 0.1 in reached runs and 9 in the others: the mean is 0.1.
  for (RunRecord& r : records) {
    r.has_motion = true;
    r.mean_abs_jerk = r.outcome == Outcome::kReached ? 0.1 : 9.0;
    r.angular_effort = r.outcome == Outcome::kReached ? 2.0 : 9.0;
  }
  const WorldSummary summary = Summarize(world, records);
  for (const PlannerSummary& p : summary.planners) {
    EXPECT_TRUE(p.has_motion);
    EXPECT_EQ(p.mean_abs_jerk.n, p.reached);
    if (p.reached > 0) EXPECT_NEAR(p.mean_abs_jerk.mean, 0.1, 1e-12);
    if (p.reached > 0) EXPECT_NEAR(p.angular_effort.mean, 2.0, 1e-12);
    for (const auto& counter : p.mean_counters) EXPECT_FALSE(IsMotionColumn(counter.first));
  }
  EXPECT_NE(FormatSummaryJson(world, summary).find("\"mean_abs_jerk\""), std::string::npos);
  EXPECT_NE(FormatSummaryJson(world, summary).find("\"angular_effort\""), std::string::npos);
  EXPECT_NE(FormatSummaryMarkdown(world, summary, records).find("| mean abs jerk, reached |"), std::string::npos);
  EXPECT_EQ(FormatSummaryMarkdown(world, Summarize(world, TableOneRecords()), TableOneRecords()).find("jerk"),
            std::string::npos);
}

TEST(SummaryJsonTest, ValidAndCarriesTheStatistics) {
  const WorldDef world = TableOneWorld();
  const std::string json = FormatSummaryJson(world, Summarize(world, TableOneRecords()));
  EXPECT_EQ(json, FormatSummaryJson(world, Summarize(world, TableOneRecords())));
  const std::string out = RunPython(
      json,
      "import json,sys; d=json.load(sys.stdin); a,b=d[\"planners\"]; p=d[\"pairs\"][0]; "
      "print(d[\"world\"], d[\"reference_table\"], a[\"crashed\"], a[\"timeouts\"], "
      "a[\"iterations_all\"][\"mean\"], round(a[\"failure_rate_wilson95\"][1], 4), "
      "b[\"paper\"][\"ours_inside\"], p[\"first_only_crashed\"], p[\"mcnemar_exact_p\"])");
  EXPECT_EQ(out, "table1 I 10 0 81.6 0.7007 True 9 0.00390625\n");
}

TEST(SummaryJsonTest, EscapesNamesAndNullsWhatJsonCannotHold) {
  WorldDef world = TableOneWorld();
  world.name = "a \"quoted\"\\ name\n\t\x01";
  world.reference = {};
  std::vector<RunRecord> records;
  RunRecord crashed = testing::MakeRecord("A", 0, {3, 1.0, 1});
  crashed.min_clearance = std::numeric_limits<double>::infinity();
  records.push_back(crashed);
  const std::string out =
      RunPython(FormatSummaryJson(world, Summarize(world, records)),
                "import json,sys; d=json.load(sys.stdin); a=d[\"planners\"][0]; "
                "print(repr(d[\"world\"]), d[\"reference_table\"], "
                "a[\"distance_reached\"][\"mean\"], a[\"min_clearance\"][\"n\"], d[\"pairs\"])");
  EXPECT_EQ(out, "'a \"quoted\"\\\\ name\\n\\t\\x01' None None 0 []\n");
}

TEST(SummaryFilesTest, InvalidRunsStandOnTheirOwn) {
  const WorldDef world = TableOneWorld();
  std::vector<RunRecord> records = TableOneRecords();
  records[1] = testing::AsInvalid(records[1], 12);
  const WorldSummary summary = Summarize(world, records);
  const std::vector<std::string> text = Lines(FormatSummaryText(world, summary));
  EXPECT_EQ(text[1].substr(0, 55), "  A: 10/20 crashed, 1 invalid, failure 0.550 [0.342, 0.");
  const std::string md = FormatSummaryMarkdown(world, summary, records);
  EXPECT_NE(md.find("| crashed | timeouts | invalid | failure rate"), std::string::npos);
  EXPECT_NE(md.find("| A | 20 | 9 | 10 | 0 | 1 | 0.5500 "), std::string::npos);
  EXPECT_NE(md.find("| 2 | 13 | 12.0000 | 1 (invalid) |"), std::string::npos);
  const std::string out = RunPython(FormatSummaryJson(world, summary),
                                    "import json,sys; a=json.load(sys.stdin)[\"planners\"][0]; "
                                    "print(a[\"crashed\"], a[\"invalid\"], a[\"failure_rate\"])");
  EXPECT_EQ(out, "10 1 0.55\n");
  EXPECT_EQ(FormatInvalidRunsWarning(world, TableOneRecords()), "");
  records[7] = testing::AsInvalid(records[7], 3);
  EXPECT_EQ(FormatInvalidRunsWarning(world, records),
            "table1: 2 runs ended invalid (a command outside the robot's limits); the first: planner 'A' at "
            "run 1, tick 12 commanded (5, 0), outside the robot's max_speed 1; the run ends invalid");
}

TEST(SummaryTextTest, AFewLinesPerWorld) {
  const WorldDef world = TableOneWorld();
  const std::string text = FormatSummaryText(world, Summarize(world, TableOneRecords()));
  const std::vector<std::string> lines = Lines(text);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], "table1 (paper Table I)");
  EXPECT_EQ(lines[1],
            "  A: 10/20 crashed, failure 0.500 [0.299, 0.701] (paper 0.500, inside its "
            "interval), 0 timeouts, mean iterations 81.60, distance 106.6925");
  EXPECT_EQ(lines[3], "  A vs B: exact McNemar p = 0.003906 (9 vs 0 discordant of 20 pairs)");
}

}  // namespace
}  // namespace dynav
