// Ctrl-C during `dynav run` keeps every finished run; --resume completes the
// batch to exactly the files of an uninterrupted run.
#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <string>

#include "cli_runner.h"

namespace dynav {
namespace {

using testing::FreshTempDir;
using testing::ReadFile;
using testing::RunDynav;

// (planner, run) of every row, checking each row has every column.
std::multiset<std::pair<std::string, int>> RowsOf(const std::string& csv) {
  std::multiset<std::pair<std::string, int>> rows;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  const size_t columns = std::count(line.begin(), line.end(), ',');
  while (std::getline(in, line)) {
    EXPECT_EQ(static_cast<size_t>(std::count(line.begin(), line.end(), ',')), columns) << line;
    std::istringstream fields(line);
    std::string world, planner, run;
    std::getline(fields, world, ',');
    std::getline(fields, planner, ',');
    std::getline(fields, run, ',');
    rows.insert({planner, std::stoi(run)});
  }
  return rows;
}

// The batch must outlast the signal below. Under ThreadSanitizer (gcc defines
// __SANITIZE_THREAD__) dynav runs about 60 times slower and under
// AddressSanitizer about 4 times: fewer runs still take seconds, and spare CI
// minutes.
#if defined(__SANITIZE_THREAD__)
constexpr const char* kResumeRuns = "200";
#elif defined(__SANITIZE_ADDRESS__)
constexpr const char* kResumeRuns = "800";
#else
constexpr const char* kResumeRuns = "2500";
#endif

TEST(ResumeTest, InterruptedThenResumedEqualsUninterrupted) {
  const auto dir = FreshTempDir("resume");
  const std::string command = std::string("run worlds/paper/table3-fast-robot.yaml --planners A,B --runs ") +
                              kResumeRuns + " --jobs 2 --quiet --out ";
  const auto whole = dir / "whole", parts = dir / "parts";
  ASSERT_EQ(RunDynav(command + "'" + whole.string() + "'").status, 0);

  // SIGINT once the batch has finished its first run (its journal exists,
  // so the interrupt handler is in place): the exit status is 128 + 2. A
  // fixed delay was not enough on a loaded machine, where dynav's start
  // could outlast it.
  const auto folder = parts / "table3-fast-robot";
  const testing::CliResult interrupted =
      RunDynav(command + "'" + parts.string() + "'",
               "bash tests/interrupt_when_file_exists.sh '" + (parts / ".table3-fast-robot.journal").string() + "'");
  ASSERT_EQ(interrupted.status, 130) << "the batch finished before the signal; " << interrupted.err;
  EXPECT_NE(interrupted.err.find("continue with --resume"), std::string::npos) << interrupted.err;
  EXPECT_TRUE(std::filesystem::exists(folder / "RESUME.txt"));
  const auto partial = RowsOf(ReadFile(folder / "runs.csv"));
  EXPECT_GT(partial.size(), 0u);
  EXPECT_LT(partial.size(), 2 * std::stoul(kResumeRuns));
  for (const auto& row : partial) {
    EXPECT_EQ(partial.count(row), 1u);                       // no duplicates
    EXPECT_EQ(partial.count({row.first == "A" ? "B" : "A", row.second}), 1u);  // both planners
  }

  const auto resumed = RunDynav(command + "'" + parts.string() + "' --resume");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_FALSE(std::filesystem::exists(folder / "RESUME.txt"));
  for (const char* file : {"runs.csv", "summary.md", "summary.json", "world.yaml"}) {
    EXPECT_TRUE(ReadFile(whole / "table3-fast-robot" / file) == ReadFile(folder / file)) << file;
  }
}

// Issue 26: Ctrl-C in `paper` killed it, with no word of what was kept.
// Now it stops after the runs under way, says so, leaves the earlier folder
// alone (here: none), and --resume writes the uninterrupted paper's files.
TEST(ResumeTest, AnInterruptedPaperResumesToTheUninterruptedFiles) {
  const auto dir = FreshTempDir("resume-paper");
  const std::string paper = "paper --no-figures --quiet --jobs 2 --runs 30 --out ";
  ASSERT_EQ(RunDynav(paper + "'" + (dir / "whole").string() + "'").status, 0);
  const testing::CliResult interrupted =
      RunDynav(paper + "'" + (dir / "p").string() + "'",
               "bash tests/interrupt_when_file_exists.sh '" + (dir / ".p.journals" / "table1-sparse.journal").string() + "'");
  ASSERT_EQ(interrupted.status, 130) << "the paper finished before the signal; " << interrupted.err;
  EXPECT_EQ(interrupted.err, "dynav: interrupted in table1-sparse; finished runs kept in " + (dir / ".p.journals").string() +
                                 "; continue with --resume\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "p"));
  const auto resumed = RunDynav(paper + "'" + (dir / "p").string() + "' --resume");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(testing::Outputs(dir / "p"), testing::Outputs(dir / "whole"));
  EXPECT_FALSE(std::filesystem::exists(dir / ".p.journals"));
}

TEST(ResumeTest, TraceOfAResumedBatchEqualsTheWholeTrace) {
  // Without a signal: an earlier complete shard of run indices, resumed to
  // more runs, gives the trace of one run over all of them.
  const auto dir = FreshTempDir("resume-trace");
  const std::string world = "run worlds/paper/table1-sparse.yaml --trace --quiet ";
  ASSERT_EQ(RunDynav(world + "--runs 6 --out '" + (dir / "whole").string() + "'").status, 0);
  ASSERT_EQ(RunDynav(world + "--runs 3 --out '" + (dir / "parts").string() + "'").status, 0);
  ASSERT_EQ(RunDynav(world + "--runs 6 --resume --out '" + (dir / "parts").string() + "'").status, 0);
  for (const char* file : {"runs.csv", "trace.csv", "summary.md"}) {
    EXPECT_TRUE(ReadFile(dir / "whole" / "table1-sparse" / file) == ReadFile(dir / "parts" / "table1-sparse" / file))
        << file;
  }
}

TEST(ResumeTest, ARunFailingTheEnergyGuardIsLeftOutAndResumeCompletesIt) {
  // The guard never fires on correct physics; the test hook makes run 3's
  // first check fail (src/sim/energy_guard.h).
  const auto dir = FreshTempDir("resume-energy");
  const std::string command =
      "run worlds/paper/table1-sparse.yaml --planners A,B --runs 6 --jobs 2 --quiet --out ";
  const auto whole = dir / "whole", parts = dir / "parts";
  ASSERT_EQ(RunDynav(command + "'" + whole.string() + "'").status, 0);

  const auto failed = RunDynav(command + "'" + parts.string() + "'", "DYNAV_TEST_FAIL_ENERGY_RUN=3");
  EXPECT_EQ(failed.status, 1) << failed.err;
  EXPECT_NE(failed.err.find("run 3, tick 0: the obstacles' kinetic energy changed"), std::string::npos)
      << failed.err;
  const auto folder = parts / "table1-sparse";
  EXPECT_NE(ReadFile(folder / "RESUME.txt").find("failed: world "), std::string::npos);
  std::multiset<std::pair<std::string, int>> expected;
  for (const char* planner : {"A", "B"})
    for (int run : {0, 1, 2, 4, 5}) expected.insert({planner, run});
  EXPECT_EQ(RowsOf(ReadFile(folder / "runs.csv")), expected);

  const auto resumed = RunDynav(command + "'" + parts.string() + "' --resume");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_FALSE(std::filesystem::exists(folder / "RESUME.txt"));
  for (const char* file : {"runs.csv", "summary.md", "summary.json", "world.yaml"}) {
    EXPECT_TRUE(ReadFile(whole / "table1-sparse" / file) == ReadFile(folder / file)) << file;
  }
}

TEST(ResumeTest, ResumeWithAnotherSeedIsRefused) {
  const auto out = FreshTempDir("resume-seed");
  const std::string command = "run worlds/paper/table1-sparse.yaml --runs 3 --quiet --out '" + out.string() + "'";
  ASSERT_EQ(RunDynav(command).status, 0);
  const auto r = RunDynav(command + " --seed 99 --resume");
  EXPECT_EQ(r.status, 2);
  // One line naming the folder and the field.
  EXPECT_EQ(r.err, (out / "table1-sparse").string() + ": error: seed differs: 1 in " + (out / "table1-sparse").string() +
                       ", 99 in this command (--resume continues the same experiment only)\n");
}

// Issue 26: adding --trace on resume left a trace of part of the runs, listed
// in the manifest as whole; dropping it kept the old partial trace.
TEST(ResumeTest, ResumeThatAddsOrDropsTraceIsRefused) {
  for (const bool first_traced : {false, true}) {
    const auto out = FreshTempDir(std::string("resume-trace") + (first_traced ? "1" : "0"));
    const std::string command = "run worlds/paper/table1-sparse.yaml --runs 3 --quiet --out '" + out.string() + "'";
    ASSERT_EQ(RunDynav(command + (first_traced ? " --trace" : "")).status, 0);
    const std::string before = ReadFile(out / "table1-sparse" / "manifest.json");
    const auto r = RunDynav(command + " --resume" + (first_traced ? "" : " --trace"));
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.err, (out / "table1-sparse").string() + ": error: was run " + (first_traced ? "with" : "without") +
                         " --trace; --resume continues the same command only (" + (first_traced ? "add" : "drop") +
                         " --trace, or run afresh without --resume)\n");
    EXPECT_EQ(ReadFile(out / "table1-sparse" / "manifest.json"), before);
  }
}

}  // namespace
}  // namespace dynav
