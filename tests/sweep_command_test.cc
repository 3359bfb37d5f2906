// dynav sweep end to end (docs/SWEEPS.md): a cell equal to the world is
// `dynav run` of it, the paper's points appear where a cell is a paper
// world, a bad --vary stops everything before any run, shards merge and
// --resume extends into exactly the unsharded sweep, --slurm writes the
// array and its merge step. Few runs and --no-plots keep it cheap; the
// plots and the page are checked by tests/report/report_browser_test.sh and
// tests/cluster/slurm_sweep_test.sh.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_runner.h"

namespace dynav {
namespace {

namespace fs = std::filesystem;
using testing::FreshTempDir;
using testing::Outputs;
using testing::Quote;
using testing::ReadFile;
using testing::RunDynav;

const char kTableOne[] = "worlds/paper/table1-sparse.yaml";

std::vector<std::vector<std::string>> ReadCsv(const fs::path& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(ReadFile(path));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> row;
    std::stringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) row.push_back(f);
    if (!line.empty() && line.back() == ',') row.push_back("");
    rows.push_back(row);
  }
  return rows;
}

size_t Column(const std::vector<std::string>& header, const std::string& name) {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

void ExpectSameOutputs(const fs::path& a, const fs::path& b) {
  const auto fa = Outputs(a), fb = Outputs(b);
  ASSERT_FALSE(fa.empty());
  std::set<std::string> names_a, names_b;
  for (const auto& [name, bytes] : fa) names_a.insert(name);
  for (const auto& [name, bytes] : fb) names_b.insert(name);
  ASSERT_EQ(names_a, names_b);
  for (const auto& [name, bytes] : fa) EXPECT_EQ(bytes, fb.at(name)) << name;
}

TEST(SweepCommand, TheCountFiveCellIsDynavRunOfTableOne) {
  const fs::path dir = FreshTempDir("sweep-run");
  const auto sweep = RunDynav(std::string("sweep ") + kTableOne + " --vary obstacles.count=1,5,10 --runs 12 --quiet --no-plots --out " +
                              Quote(dir / "sweep"));
  ASSERT_EQ(sweep.status, 0) << sweep.err;
  const auto run = RunDynav(std::string("run ") + kTableOne + " --runs 12 --quiet --out " + Quote(dir / "run"));
  ASSERT_EQ(run.status, 0) << run.err;
  for (const char* file : {"runs.csv", "summary.md", "summary.json", "world.yaml"})
    EXPECT_EQ(ReadFile(dir / "sweep/cells/obstacles.count=5" / file), ReadFile(dir / "run/table1-sparse" / file)) << file;

  // sweep.csv's count-5 rows against crashes counted in run's runs.csv.
  const auto runs = ReadCsv(dir / "run/table1-sparse/runs.csv");
  std::map<std::string, int> crashed;
  for (size_t i = 1; i < runs.size(); ++i) crashed[runs[i][Column(runs[0], "planner")]] += runs[i][Column(runs[0], "outcome")] == "crashed";
  const auto rows = ReadCsv(dir / "sweep/sweep.csv");
  const size_t planners = crashed.size();  // the world's: A, B, C and O
  ASSERT_EQ(rows.size(), 1u + 3 * planners);
  const auto& h = rows[0];
  EXPECT_EQ(h[0], "obstacles.count");
  EXPECT_EQ(h[1], "planner");
  int seen = 0;
  for (size_t i = 1; i < rows.size(); ++i) {
    const auto& r = rows[i];
    EXPECT_EQ(r.size(), h.size());
    const double lo = std::stod(r[Column(h, "crash_lo")]), hi = std::stod(r[Column(h, "crash_hi")]);
    const double rate = std::stod(r[Column(h, "crash_rate")]);
    EXPECT_LE(lo, rate);
    EXPECT_LE(rate, hi);
    // The cells that are paper worlds carry the paper's rate: Table I at 5 obstacles, IV at 10.
    const std::string table = r[Column(h, "paper_table")];
    // (the paper ran A and B only: C's and O's rows carry no table).
    const bool in_paper = r[1] == "A" || r[1] == "B";
    EXPECT_EQ(table, !in_paper ? "" : r[0] == "5" ? "I" : r[0] == "10" ? "IV" : "") << r[0] << " " << r[1];
    if (r[0] != "5") continue;
    ++seen;
    EXPECT_EQ(r[Column(h, "runs")], "12");
    EXPECT_EQ(std::stoi(r[Column(h, "crashed")]), crashed[r[1]]) << r[1];
    EXPECT_NEAR(rate, crashed[r[1]] / 12.0, 1e-9);  // %.10g
    // The paper ran A and B only.
    EXPECT_EQ(r[Column(h, "paper_crash_rate")], r[1] == "A" ? "0.5" : r[1] == "B" ? "0.05" : "") << r[1];
    // SPL over all runs: the mean of runs.csv's spl column of this planner.
    double spl = 0.0;
    for (size_t j = 1; j < runs.size(); ++j)
      if (runs[j][Column(runs[0], "planner")] == r[1]) spl += std::stod(runs[j][Column(runs[0], "spl")]) / 12.0;
    EXPECT_NEAR(std::stod(r[Column(h, "spl_mean")]), spl, 1e-9) << r[1];
  }
  EXPECT_EQ(seen, static_cast<int>(planners));
  // sweep_runs.csv: the cells' runs.csv rows behind their values.
  const auto all_runs = ReadCsv(dir / "sweep/sweep_runs.csv");
  EXPECT_EQ(all_runs.size(), 1u + 3 * planners * 12);
  EXPECT_EQ(all_runs[0][0], "obstacles.count");
  EXPECT_EQ(std::vector<std::string>(all_runs[0].begin() + 1, all_runs[0].end()), runs[0]);
  EXPECT_NE(ReadFile(dir / "sweep/report.html").find("<table>"), std::string::npos);
  fs::remove_all(dir);
}

TEST(SweepCommand, ABadVaryValueStopsBeforeAnyRunWithOneLine) {
  const fs::path dir = FreshTempDir("sweep-bad");
  // The first cell is fine; the second is not: nothing runs, nothing is written.
  const auto r = RunDynav(std::string("sweep ") + kTableOne + " --vary obstacles.count=5,abc --runs 2 --quiet --out " +
                          Quote(dir / "out"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, std::string(kTableOne) +
                       ":13:3: error: obstacles.count: expected an integer, got 'abc' (obstacles.count=abc from --vary)\n");
  EXPECT_FALSE(fs::exists(dir / "out"));
  const auto range = RunDynav(std::string("sweep ") + kTableOne + " --vary obstacles.count=3:1:1 --out " + Quote(dir / "out"));
  EXPECT_EQ(range.status, 2);
  EXPECT_NE(range.err.find("--vary 'obstacles.count=3:1:1': the range's TO is below its FROM"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST(SweepCommand, ARangeGivesEveryStepWithItsEnd) {
  const fs::path dir = FreshTempDir("sweep-range");
  const auto r = RunDynav(std::string("sweep ") + kTableOne +
                          " --vary obstacles.max_speed=0.5:1.5:0.25 --runs 1 --planners A --quiet --no-plots --out " +
                          Quote(dir / "out"));
  ASSERT_EQ(r.status, 0) << r.err;
  std::vector<std::string> values;
  const auto rows = ReadCsv(dir / "out/sweep.csv");
  for (size_t i = 1; i < rows.size(); ++i) values.push_back(rows[i][0]);
  EXPECT_EQ(values, (std::vector<std::string>{"0.5", "0.75", "1", "1.25", "1.5"}));
  EXPECT_TRUE(fs::exists(dir / "out/cells/obstacles.max_speed=1.25/runs.csv"));
  fs::remove_all(dir);
}

// Issue 26: a sweep over an older one kept the old cells/ folders (six cells
// on disk, two in the report).
TEST(SweepCommand, ASweepOverAnOlderSweepKeepsNoOldCell) {
  const fs::path dir = FreshTempDir("sweep-over");
  const std::string sweep = std::string("sweep ") + kTableOne + " --runs 1 --planners A --quiet --no-plots --out " +
                            Quote(dir / "out") + " --vary obstacles.count=";
  ASSERT_EQ(RunDynav(sweep + "1,2,3").status, 0);
  ASSERT_EQ(RunDynav(sweep + "4").status, 0);
  std::vector<std::string> cells;
  for (const auto& entry : fs::directory_iterator(dir / "out/cells")) cells.push_back(entry.path().filename().string());
  EXPECT_EQ(cells, std::vector<std::string>{"obstacles.count=4"});
  fs::remove_all(dir);
}

TEST(SweepCommand, ShardsMergeAndResumeGiveTheUnshardedSweep) {
  const fs::path dir = FreshTempDir("sweep-shards");
  const std::string sweep = std::string("sweep ") + kTableOne +
                            " --vary obstacles.count=1,5 --vary robot.max_speed=1,2 --runs 4 --quiet --no-plots";
  ASSERT_EQ(RunDynav(sweep + " --out " + Quote(dir / "whole")).status, 0);
  for (int k = 1; k <= 2; ++k) {
    const auto r = RunDynav(sweep + " --shard " + std::to_string(k) + "/2 --out " + Quote(dir / ("s" + std::to_string(k))));
    ASSERT_EQ(r.status, 0) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "s1/sweep.csv"));  // a shard is not a sweep
  const auto merged = RunDynav(sweep + " --merge --out " + Quote(dir / "merged") + " " + Quote(dir / "s2") + " " + Quote(dir / "s1"));
  ASSERT_EQ(merged.status, 0) << merged.err;
  ExpectSameOutputs(dir / "whole", dir / "merged");
  // One shard alone is refused: rows are missing.
  const auto half = RunDynav(sweep + " --merge --out " + Quote(dir / "half") + " " + Quote(dir / "s1"));
  EXPECT_EQ(half.status, 2);
  EXPECT_NE(half.err.find("shard 2/2 is not among the folders given"), std::string::npos) << half.err;
  // Shards of another sweep (another seed) are refused, naming the field.
  const auto other = RunDynav(sweep + " --seed 9 --merge --out " + Quote(dir / "other") + " " + Quote(dir / "s1") + " " +
                              Quote(dir / "s2"));
  EXPECT_EQ(other.status, 2);
  EXPECT_NE(other.err.find("seed differs"), std::string::npos) << other.err;
  // --resume with more runs extends every cell to what a fresh sweep writes.
  const std::string more = std::string("sweep ") + kTableOne +
                           " --vary obstacles.count=1,5 --vary robot.max_speed=1,2 --runs 6 --quiet --no-plots";
  ASSERT_EQ(RunDynav(more + " --resume --out " + Quote(dir / "whole")).status, 0);
  ASSERT_EQ(RunDynav(more + " --out " + Quote(dir / "fresh")).status, 0);
  ExpectSameOutputs(dir / "whole", dir / "fresh");
  fs::remove_all(dir);
}

// Where a sweep or paper into folder keeps its journals (src/cli/run_journal.h).
fs::path JournalsOf(const fs::path& folder) {
  return folder.parent_path() / ("." + folder.filename().string() + ".journals");
}

// The finished rows in those journals.
size_t JournalRows(const fs::path& folder) {
  size_t rows = 0;
  std::error_code missing;
  for (const auto& entry : fs::directory_iterator(JournalsOf(folder), missing)) {
    std::istringstream in(ReadFile(entry.path()));
    // Past the fingerprint (#) and runs.csv's header (world,...), a row per run.
    for (std::string line; std::getline(in, line);)
      rows += !line.empty() && line[0] != '#' && line.rfind("world,", 0) != 0;
  }
  return rows;
}

// Issue 26: kill -9 during a sweep lost every run since it began (rows
// reached disk only with the whole folder). Each cell's journal now keeps
// them as they finish, and --resume continues from the journals to the
// files of an uninterrupted sweep, leaving nothing beside the folder. The
// sweep is killed over an older sweep of another seed, which the kill left
// in place and --resume must not take for its own.
TEST(SweepCommand, AKilledSweepResumesFromItsJournalsToTheUninterruptedFiles) {
  const fs::path dir = FreshTempDir("sweep-kill");
  const std::string sweep = std::string("sweep ") + kTableOne +
                            " --vary obstacles.count=1,5,10 --runs 20 --jobs 2 --quiet --no-plots --out ";
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(RunDynav(sweep + Quote(dir / "whole")).status, 0);
  const double whole = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // SIGKILL part-way (timeout's status 137); on a machine so loaded that no
  // run has finished by then, or so idle that the sweep has, try again.
  size_t kept = 0;
  for (double part : {0.5, 0.3, 0.7, 0.85}) {
    fs::remove_all(dir / "parts");
    fs::remove_all(JournalsOf(dir / "parts"));
    ASSERT_EQ(RunDynav(std::string("sweep ") + kTableOne + " --vary obstacles.count=1,5,10 --runs 1 --seed 9 --quiet " +
                       "--no-plots --out " + Quote(dir / "parts"))
                  .status,
              0);
    const auto killed = RunDynav(sweep + Quote(dir / "parts"), "timeout -s KILL " + std::to_string(part * whole));
    kept = JournalRows(dir / "parts");
    if (killed.status == 137 && kept > 0) break;
  }
  ASSERT_GT(kept, 0u) << "no kill came between the first finished run and the end";
  EXPECT_NE(Outputs(dir / "parts").at("sweep.csv"), Outputs(dir / "whole").at("sweep.csv"));  // still seed 9's
  const auto resumed = RunDynav(sweep + Quote(dir / "parts") + " --resume");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  ExpectSameOutputs(dir / "whole", dir / "parts");
  std::vector<std::string> beside;
  for (const auto& entry : fs::directory_iterator(dir)) beside.push_back(entry.path().filename().string());
  std::sort(beside.begin(), beside.end());
  EXPECT_EQ(beside, (std::vector<std::string>{"parts", "whole"}));  // no journal or staging folder left
  fs::remove_all(dir);
}

// Issue 26: a sweep that failed to write its folder (here an injected
// failure at the final rename) lost every computed run. Its journals keep
// them: --resume simulates none again (run 0, which would now fail the
// energy guard, is not rerun) and writes the sweep's files.
TEST(SweepCommand, ASweepThatFailsToWriteKeepsItsRunsForResume) {
  const fs::path dir = FreshTempDir("sweep-fail");
  const std::string sweep = std::string("sweep ") + kTableOne + " --vary obstacles.count=1,5 --runs 3 --quiet --no-plots --out ";
  ASSERT_EQ(RunDynav(sweep + Quote(dir / "whole")).status, 0);
  const auto failed = RunDynav(sweep + Quote(dir / "parts"), "DYNAV_TEST_FAIL_OUTPUT=rename");
  EXPECT_EQ(failed.status, 1) << failed.err;
  EXPECT_FALSE(fs::exists(dir / "parts"));
  EXPECT_EQ(JournalRows(dir / "parts"), 2u * 3u * 4u);  // cells x runs x planners
  const auto resumed = RunDynav(sweep + Quote(dir / "parts") + " --resume", "DYNAV_TEST_FAIL_ENERGY_RUN=0");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  ExpectSameOutputs(dir / "whole", dir / "parts");
  EXPECT_EQ(JournalRows(dir / "parts"), 0u);
  fs::remove_all(dir);
}

TEST(SweepCommand, SlurmWritesTheArrayAndTheMergeStepAndRunsNothing) {
  const fs::path dir = FreshTempDir("sweep-slurm");
  const auto r = RunDynav(std::string("sweep ") + kTableOne + " --vary obstacles.count=1,5 --runs 8 --jobs 2 --slurm 3 --out " +
                          Quote(dir / "job"));
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string array = ReadFile(dir / "job/sweep.sbatch");
  EXPECT_NE(array.find("#SBATCH --array=1-3\n"), std::string::npos) << array;
  EXPECT_NE(array.find("#SBATCH --cpus-per-task=2\n"), std::string::npos);
  EXPECT_NE(array.find("'--vary' 'obstacles.count=1,5' '--runs' '8' '--jobs' '2' --quiet --shard \"$k/3\""),
            std::string::npos)
      << array;
  const std::string merge = ReadFile(dir / "job/merge.sh");
  EXPECT_NE(merge.find("--merge --out '" + (dir / "job/sweep").string() + "' '" + (dir / "job/shards/1").string() + "'"),
            std::string::npos)
      << merge;
  EXPECT_FALSE(fs::exists(dir / "job/cells"));
  EXPECT_FALSE(fs::exists(dir / "job/shards"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dynav
