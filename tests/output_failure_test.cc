// A failure or a kill while `run --resume`, `merge` or `paper` writes its
// folder loses and corrupts nothing already on disk: the folder keeps every
// old file byte for byte, and the next attempt completes (output_set.h's
// test hook injects the failure at each phase).
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "cli_runner.h"

namespace dynav {
namespace {

namespace fs = std::filesystem;
using testing::FreshTempDir;
using testing::Quote;
using testing::ReadFile;
using testing::RunDynav;
using testing::Snapshot;

struct Phase {
  std::string env;
  int status;  // 1: an internal error; 137: the hook ends the process as a kill would
};

const std::vector<Phase> kPhases = {
    {"DYNAV_TEST_FAIL_OUTPUT=stage", 1}, {"DYNAV_TEST_FAIL_OUTPUT=write", 1},
    {"DYNAV_TEST_FAIL_OUTPUT=sync", 1},  {"DYNAV_TEST_FAIL_OUTPUT=link", 1},
    {"DYNAV_TEST_FAIL_OUTPUT=rename", 1},
    {"DYNAV_TEST_NO_EXCHANGE=1 DYNAV_TEST_FAIL_OUTPUT=rename-second", 1},
    {"DYNAV_TEST_FAIL_OUTPUT=rename:exit", 137}};

const std::string kWorld = "worlds/paper/table1-sparse.yaml";

TEST(OutputFailure, ResumeKeepsEveryFinishedRowThroughAFailureAtEachPhase) {
  const auto dir = FreshTempDir("fail-resume");
  const std::string run = "run " + kWorld + " --quiet ";
  ASSERT_EQ(RunDynav(run + "--runs 6 --out " + Quote(dir / "whole")).status, 0);
  ASSERT_EQ(RunDynav(run + "--runs 3 --out " + Quote(dir / "parts")).status, 0);
  const auto before = Snapshot(dir / "parts");
  for (const Phase& phase : kPhases) {
    const auto r = RunDynav(run + "--runs 6 --resume --out " + Quote(dir / "parts"), phase.env);
    EXPECT_EQ(r.status, phase.status) << phase.env << ": " << r.err;
    if (phase.status == 1) EXPECT_NE(r.err.find("injected failure"), std::string::npos) << r.err;
    // The failed write leaves the finished runs in the journal for --resume (issue 26).
    auto after = Snapshot(dir / "parts");
    EXPECT_EQ(after.erase(".table1-sparse.journal"), 1u) << phase.env;
    EXPECT_EQ(after, before) << phase.env;
  }
  ASSERT_EQ(RunDynav(run + "--runs 6 --resume --out " + Quote(dir / "parts")).status, 0);
  EXPECT_EQ(ReadFile(dir / "parts" / "table1-sparse" / "runs.csv"),
            ReadFile(dir / "whole" / "table1-sparse" / "runs.csv"));
}

TEST(OutputFailure, MergeIntoAnEarlierMergeKeepsItThroughAFailureAtEachPhase) {
  const auto dir = FreshTempDir("fail-merge");
  for (const char* runs : {"4", "6"})
    for (const char* k : {"1", "2"})
      ASSERT_EQ(RunDynav("run " + kWorld + " --quiet --runs " + runs + " --shard " + k + "/2 --out " +
                         Quote(dir / (std::string("r") + runs + "s" + k)))
                    .status,
                0);
  auto merge = [&](const char* runs, const std::string& env) {
    return RunDynav("merge --out " + Quote(dir / "m") + " " + Quote(dir / (std::string("r") + runs + "s1")) + " " +
                        Quote(dir / (std::string("r") + runs + "s2")),
                    env);
  };
  ASSERT_EQ(merge("4", "").status, 0);
  const auto before = Snapshot(dir / "m");
  for (const Phase& phase : kPhases) {
    EXPECT_EQ(merge("6", phase.env).status, phase.status) << phase.env;
    EXPECT_EQ(Snapshot(dir / "m"), before) << phase.env;
  }
  ASSERT_EQ(merge("6", "").status, 0);
  EXPECT_NE(Snapshot(dir / "m"), before);
}

TEST(OutputFailure, PaperKeepsTheEarlierReportThroughAFailureAtEachPhase) {
  const auto dir = FreshTempDir("fail-paper");
  const std::string paper = "paper --no-figures --quiet --out " + Quote(dir / "p") + " --runs ";
  ASSERT_EQ(RunDynav(paper + "2").status, 0);
  const auto before = Snapshot(dir);
  for (const Phase& phase : kPhases) {
    EXPECT_EQ(RunDynav(paper + "3", phase.env).status, phase.status) << phase.env;
    // Nothing changes beside the folder either, but for the journals that
    // keep the finished runs for --resume (issue 26).
    auto after = Snapshot(dir);
    size_t journal_entries = 0;
    for (auto at = after.begin(); at != after.end();)
      at = at->first.rfind(".p.journals", 0) == 0 ? (++journal_entries, after.erase(at)) : std::next(at);
    // The folder and one journal per table, but for a failure to stage,
    // which comes before any run.
    EXPECT_EQ(journal_entries, phase.env == "DYNAV_TEST_FAIL_OUTPUT=stage" ? 0u : 5u) << phase.env;
    EXPECT_EQ(after, before) << phase.env;
  }
}

// Issue 26: a paper that failed to write its folder lost every computed run.
// Its journals keep them: --resume simulates none again (run 0, which would
// now fail the energy guard, is not rerun) and writes the uninterrupted
// paper's files.
TEST(OutputFailure, APaperThatFailsToWriteKeepsItsRunsForResume) {
  const auto dir = FreshTempDir("fail-paper-resume");
  const std::string paper = "paper --no-figures --quiet --runs 2 --out ";
  ASSERT_EQ(RunDynav(paper + Quote(dir / "whole")).status, 0);
  EXPECT_EQ(RunDynav(paper + Quote(dir / "p"), "DYNAV_TEST_FAIL_OUTPUT=rename").status, 1);
  EXPECT_FALSE(fs::exists(dir / "p"));
  EXPECT_TRUE(fs::is_directory(dir / ".p.journals"));
  const auto resumed = RunDynav(paper + Quote(dir / "p") + " --resume", "DYNAV_TEST_FAIL_ENERGY_RUN=0");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(testing::Outputs(dir / "p"), testing::Outputs(dir / "whole"));
  EXPECT_FALSE(fs::exists(dir / ".p.journals"));  // removed once the folder holds the rows
  // Without the journals, that run is simulated and fails (the hook works).
  EXPECT_EQ(RunDynav(paper + Quote(dir / "q"), "DYNAV_TEST_FAIL_ENERGY_RUN=0").status, 1);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dynav
