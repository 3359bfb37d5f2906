// runs.csv and timings.csv.
#include <algorithm>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <tuple>

#include "base/number_format.h"
#include "dynav/input_error.h"
#include "dynav/planner_registry.h"
#include "report/report_files.h"
#include "report/csv.h"

namespace dynav {
namespace {

using report::CsvField;
using report::CsvRow;

// runs.csv's columns (dynav/run_record.h): the head, a column per counter,
// the tail.
std::string JoinColumns(const char* const* begin, const char* const* end) {
  std::string joined;
  for (const char* const* c = begin; c != end; ++c) joined += (joined.empty() ? "" : ",") + std::string(*c);
  return joined;
}
const std::string kRunsHead = JoinColumns(std::begin(kRunsCsvHeadColumns), std::end(kRunsCsvHeadColumns));
const std::string kRunsTail = JoinColumns(std::begin(kRunsCsvTailColumns), std::end(kRunsCsvTailColumns));
constexpr size_t kHeadColumns = std::size(kRunsCsvHeadColumns);
constexpr char kTimingsHeader[] = "planner,run,plan_us_mean,plan_us_max";
constexpr std::int64_t kIntMax = std::numeric_limits<int>::max();

std::vector<std::string> SplitHeader(const std::string& header) {
  std::vector<std::string> names;
  size_t start = 0;
  for (size_t comma; (comma = header.find(',', start)) != std::string::npos; start = comma + 1)
    names.push_back(header.substr(start, comma - start));
  names.push_back(header.substr(start));
  return names;
}

// The hit column: empty (no crash), "static", or the obstacle's id.
std::string HitText(int hit) {
  if (hit == RunRecord::kHitNone) return "";
  if (hit == RunRecord::kHitStatic) return "static";
  return std::to_string(hit);
}

// The ticks to the goal of a reached run; -1 for the others.
int TicksToGoal(const RunRecord& r) { return r.outcome == Outcome::kReached ? r.ticks : -1; }

std::vector<RunRecord> Sorted(const std::vector<RunRecord>& records) {
  std::vector<RunRecord> sorted = records;
  SortRecords(&sorted);
  return sorted;
}

std::string RunsHeader(const std::vector<std::string>& counter_columns) {
  std::string header = kRunsHead;
  for (const std::string& name : counter_columns) header += "," + name;
  return header + "," + kRunsTail;
}

// The counter columns the first line of a runs.csv names, or an InputError
// at line 1 when it is not a runs.csv header.
std::vector<std::string> CounterColumnsOfHeader(const std::string& text, const std::string& file_name) {
  std::string first = text.substr(0, text.find('\n'));
  if (!first.empty() && first.back() == '\r') first.pop_back();
  const std::vector<std::string> names = SplitHeader(first);
  const std::vector<std::string> head = SplitHeader(kRunsHead), tail = SplitHeader(kRunsTail);
  const auto fail = [&] {
    throw InputError(file_name, 1, 1,
                     "expected the header '" + kRunsHead + ",[counters,]" + kRunsTail + "'");
  };
  if (names.size() < head.size() + tail.size() || !std::equal(head.begin(), head.end(), names.begin()) ||
      !std::equal(tail.begin(), tail.end(), names.end() - static_cast<std::ptrdiff_t>(tail.size())))
    fail();
  std::vector<std::string> counters(names.begin() + static_cast<std::ptrdiff_t>(head.size()),
                                    names.end() - static_cast<std::ptrdiff_t>(tail.size()));
  std::set<std::string> seen(head.begin(), head.end());
  seen.insert(tail.begin(), tail.end());
  for (const std::string& name : counters)
    if (!(IsCounterName(name) || IsMotionColumn(name)) || !seen.insert(name).second) fail();
  return counters;
}

RunRecord ParseRunRow(const CsvRow& row, const std::vector<std::string>& counter_columns) {
  RunRecord r;
  r.world = row.Text(0);
  r.planner = row.Text(1);
  if (r.planner.empty()) row.Fail(1, "expected a planner name");
  r.run = static_cast<int>(row.Int(2, 0, kIntMax));
  r.seed = row.UInt64(3);
  if (!ParseOutcome(row.Text(4), &r.outcome)) row.Fail(4, "expected reached, crashed, timeout or invalid");
  r.crashed = static_cast<int>(row.Int(5, 0, 1));
  if ((r.crashed == 1) != (r.outcome == Outcome::kCrashed))
    row.Fail(5, "crashed must be 1 exactly when outcome is crashed");
  r.iterations = static_cast<int>(row.Int(6, 0, kIntMax));
  r.moves = static_cast<int>(row.Int(7, 0, kIntMax));
  r.ticks = static_cast<int>(row.Int(8, 0, kIntMax));
  r.distance = row.Double(9);
  r.min_clearance = row.Double(10);
  r.crash_time = row.Double(11);
  size_t column = kHeadColumns;
  for (const std::string& name : counter_columns) {
    if (IsMotionColumn(name)) {
      r.has_motion = true;
      const double value = row.Double(column);
      if (!(value >= 0.0)) row.Fail(column, name + " must be a number >= 0");
      (name == kRunsCsvMotionColumns[0] ? r.mean_abs_jerk : r.angular_effort) = value;
      ++column;
      continue;
    }
    r.counters.emplace_back(name, row.Int(column++, std::numeric_limits<std::int64_t>::min(),
                                          std::numeric_limits<std::int64_t>::max()));
  }
  const size_t hit_column = column, spl_column = column + 1, ticks_column = column + 2;
  const std::string hit = row.Text(hit_column);
  if (hit.empty()) {
    r.hit = RunRecord::kHitNone;
  } else if (hit == "static") {
    r.hit = RunRecord::kHitStatic;
  } else {
    r.hit = static_cast<int>(row.Int(hit_column, 0, kIntMax));
  }
  if ((r.hit != RunRecord::kHitNone) != (r.outcome == Outcome::kCrashed))
    row.Fail(hit_column, "hit must name what was hit (an obstacle id or static) exactly when outcome is crashed");
  r.spl = row.Double(spl_column);
  if (!(r.spl >= 0.0 && r.spl <= 1.0)) row.Fail(spl_column, "spl must lie in [0, 1]");
  if (row.Int(ticks_column, -1, kIntMax) != TicksToGoal(r))
    row.Fail(ticks_column, "ticks_to_goal must be ticks for a reached run and -1 otherwise");
  return r;
}

}  // namespace

void SortRecords(std::vector<RunRecord>* records) {
  std::stable_sort(records->begin(), records->end(), [](const RunRecord& a, const RunRecord& b) {
    return std::tie(a.planner, a.run, a.world) < std::tie(b.planner, b.run, b.world);
  });
}

std::vector<std::string> CounterColumns(const std::vector<RunRecord>& records) {
  std::set<std::string> names;
  bool motion = false;
  for (const RunRecord& r : records) {
    for (const auto& counter : r.counters) names.insert(counter.first);
    motion = motion || r.has_motion;
  }
  std::vector<std::string> columns(names.begin(), names.end());
  if (motion) columns.insert(columns.end(), std::begin(kRunsCsvMotionColumns), std::end(kRunsCsvMotionColumns));
  return columns;
}

std::string FormatRunsCsv(const std::vector<RunRecord>& records) {
  return FormatRunsCsv(records, CounterColumns(records));
}

std::string FormatRunsCsv(const std::vector<RunRecord>& records, const std::vector<std::string>& counter_columns) {
  std::string out = RunsHeader(counter_columns) + "\n";
  for (const RunRecord& r : Sorted(records)) {
    out += CsvField(r.world) + "," + CsvField(r.planner) + "," + std::to_string(r.run) + "," +
           std::to_string(r.seed) + "," + OutcomeName(r.outcome) + "," + std::to_string(r.crashed) +
           "," + std::to_string(r.iterations) + "," + std::to_string(r.moves) + "," +
           std::to_string(r.ticks) + "," + FormatG10(r.distance) + "," +
           FormatG10(r.min_clearance) + "," + FormatG10(r.crash_time) + ",";
    for (const std::string& name : counter_columns)
      out += (IsMotionColumn(name) ? FormatG10(MotionValue(r, name)) : std::to_string(CounterValue(r, name))) + ",";
    out += HitText(r.hit) + "," + FormatG10(r.spl) + "," + std::to_string(TicksToGoal(r)) + "\n";
  }
  return out;
}

RunRecord AsStoredInRunsCsv(const RunRecord& record) {
  RunRecord stored = record;
  for (double* x : {&stored.distance, &stored.min_clearance, &stored.crash_time, &stored.spl,
                    &stored.mean_abs_jerk, &stored.angular_effort})
    *x = RoundG10(*x);
  return stored;
}

std::vector<RunRecord> AsStoredInRunsCsv(const std::vector<RunRecord>& records) {
  std::vector<RunRecord> stored = Sorted(records);
  for (RunRecord& r : stored) r = AsStoredInRunsCsv(r);
  return stored;
}

std::vector<RunRecord> ParseRunsCsv(const std::string& text, const std::string& file_name) {
  const std::vector<std::string> counter_columns = CounterColumnsOfHeader(text, file_name);
  const std::string header_line = RunsHeader(counter_columns);
  const std::vector<std::string> header = SplitHeader(header_line);
  const std::vector<std::string> lines = report::CsvDataLines(text, file_name, header_line);
  std::vector<RunRecord> records;
  std::map<std::tuple<std::string, std::string, int>, int> first_line;
  for (size_t i = 0; i < lines.size(); ++i) {
    const CsvRow row(file_name, static_cast<int>(i) + 2, header, lines[i]);
    records.push_back(ParseRunRow(row, counter_columns));
    const RunRecord& r = records.back();
    const auto [at, fresh] = first_line.emplace(std::tie(r.world, r.planner, r.run), row.line());
    if (!fresh)
      throw InputError(file_name, row.line(), 1,
                       "duplicate row for planner " + r.planner + " run " + std::to_string(r.run) +
                           " (first at line " + std::to_string(at->second) + ")");
  }
  return records;
}

std::string FormatTimingsCsv(const std::vector<RunRecord>& records) {
  std::string out = std::string(kTimingsHeader) + "\n";
  for (const RunRecord& r : Sorted(records)) {
    out += CsvField(r.planner) + "," + std::to_string(r.run) + "," + FormatG10(r.plan_us_mean) +
           "," + FormatG10(r.plan_us_max) + "\n";
  }
  return out;
}

void ParseTimingsCsv(const std::string& text, const std::string& file_name,
                     std::vector<RunRecord>* records) {
  std::map<std::pair<std::string, int>, RunRecord*> by_key;
  for (RunRecord& r : *records) by_key[{r.planner, r.run}] = &r;
  const std::vector<std::string> header = SplitHeader(kTimingsHeader);
  const std::vector<std::string> lines = report::CsvDataLines(text, file_name, kTimingsHeader);
  for (size_t i = 0; i < lines.size(); ++i) {
    const CsvRow row(file_name, static_cast<int>(i) + 2, header, lines[i]);
    const int run = static_cast<int>(row.Int(1, 0, kIntMax));
    const auto match = by_key.find({row.Text(0), run});
    if (match == by_key.end()) row.Fail(0, "no run of this planner and index in runs.csv");
    match->second->plan_us_mean = row.Double(2);
    match->second->plan_us_max = row.Double(3);
  }
}

}  // namespace dynav
