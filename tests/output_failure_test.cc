// A failure or a kill while `run --resume`, `merge` or `paper` writes its
// folder loses and corrupts nothing already on disk: the folder keeps every
// old file byte for byte, and the next attempt completes (output_set.h's
// test hook injects the failure at each phase).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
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

// A mount point's set is staged inside it and moved in entry by entry
// (output_set.h); DYNAV_TEST_IN_PLACE=1 takes that path for every folder
// that exists, so the tests below create their targets first.
const std::string kInPlace = "DYNAV_TEST_IN_PLACE=1 ";
const std::vector<Phase> kInPlacePhases = {
    {"DYNAV_TEST_FAIL_OUTPUT=stage", 1}, {"DYNAV_TEST_FAIL_OUTPUT=write", 1},
    {"DYNAV_TEST_FAIL_OUTPUT=sync", 1},  {"DYNAV_TEST_FAIL_OUTPUT=rename", 1},
    {"DYNAV_TEST_FAIL_OUTPUT=rename-second", 1}};

// Erases the journals (beside a folder, or in it when it is a mount point)
// from a snapshot and says how many entries they were.
size_t EraseJournals(std::map<std::string, std::string>* snapshot) {
  size_t erased = 0;
  for (auto at = snapshot->begin(); at != snapshot->end();)
    at = at->first.find(".journal") != std::string::npos ? (++erased, snapshot->erase(at)) : std::next(at);
  return erased;
}

const std::string kWorld = "worlds/paper/table1-sparse.yaml";

void ExpectResumeKeepsEveryFinishedRow(const std::string& name, const std::vector<Phase>& phases,
                                       const std::string& mode) {
  const auto dir = FreshTempDir(name);
  const std::string run = "run " + kWorld + " --quiet ";
  ASSERT_EQ(RunDynav(run + "--runs 6 --out " + Quote(dir / "whole")).status, 0);
  if (!mode.empty()) fs::create_directories(dir / "parts" / "table1-sparse");
  ASSERT_EQ(RunDynav(run + "--runs 3 --out " + Quote(dir / "parts"), mode).status, 0);
  const auto before = Snapshot(dir / "parts");
  for (const Phase& phase : phases) {
    const auto r = RunDynav(run + "--runs 6 --resume --out " + Quote(dir / "parts"), mode + phase.env);
    EXPECT_EQ(r.status, phase.status) << phase.env << ": " << r.err;
    if (phase.status == 1) EXPECT_NE(r.err.find("injected failure"), std::string::npos) << r.err;
    // The failed write leaves the finished runs in the journal for --resume (issue 26).
    auto after = Snapshot(dir / "parts");
    EXPECT_EQ(EraseJournals(&after), 1u) << phase.env;
    EXPECT_EQ(after, before) << phase.env;
  }
  ASSERT_EQ(RunDynav(run + "--runs 6 --resume --out " + Quote(dir / "parts"), mode).status, 0);
  EXPECT_EQ(ReadFile(dir / "parts" / "table1-sparse" / "runs.csv"),
            ReadFile(dir / "whole" / "table1-sparse" / "runs.csv"));
  auto resumed = Snapshot(dir / "parts");
  EXPECT_EQ(EraseJournals(&resumed), 0u);  // removed once the folder holds the rows
}

TEST(OutputFailure, ResumeKeepsEveryFinishedRowThroughAFailureAtEachPhase) {
  ExpectResumeKeepsEveryFinishedRow("fail-resume", kPhases, "");
}

// Issue 26: `--out` at a mount point failed at the final swap.
TEST(OutputFailure, ResumeIntoAMountPointKeepsEveryFinishedRowThroughAFailureAtEachPhase) {
  ExpectResumeKeepsEveryFinishedRow("fail-resume-in-place", kInPlacePhases, kInPlace);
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

void ExpectPaperKeepsTheEarlierReport(const std::string& name, const std::vector<Phase>& phases,
                                      const std::string& mode) {
  const auto dir = FreshTempDir(name);
  const std::string paper = "paper --no-figures --quiet --out " + Quote(dir / "p") + " --runs ";
  if (!mode.empty()) fs::create_directories(dir / "p");
  ASSERT_EQ(RunDynav(paper + "2", mode).status, 0);
  const auto before = Snapshot(dir);
  for (const Phase& phase : phases) {
    EXPECT_EQ(RunDynav(paper + "3", mode + phase.env).status, phase.status) << phase.env;
    // Nothing changes beside the folder either, but for the journals that
    // keep the finished runs for --resume (issue 26).
    auto after = Snapshot(dir);
    // The folder and one journal per table, but for a failure to stage,
    // which comes before any run.
    EXPECT_EQ(EraseJournals(&after), phase.env == "DYNAV_TEST_FAIL_OUTPUT=stage" ? 0u : 5u) << phase.env;
    EXPECT_EQ(after, before) << phase.env;
  }
}

TEST(OutputFailure, PaperKeepsTheEarlierReportThroughAFailureAtEachPhase) {
  ExpectPaperKeepsTheEarlierReport("fail-paper", kPhases, "");
}

TEST(OutputFailure, PaperIntoAMountPointKeepsTheEarlierReportThroughAFailureAtEachPhase) {
  ExpectPaperKeepsTheEarlierReport("fail-paper-in-place", kInPlacePhases, kInPlace);
}

// Issue 26: `paper --out` at a mount point failed at the final swap ("Device
// or resource busy"). A bind mount in a mount namespace of its own is a real
// one: rename(2) refuses it as it would a disk's.
TEST(OutputFailure, PaperIntoARealMountPointWritesAndReplacesItsSet) {
  const auto dir = FreshTempDir("mount-point");
  fs::create_directories(dir / "m");
  if (std::system("unshare -m true 2>/dev/null") != 0) GTEST_SKIP() << "no mount namespaces here (needs root)";
  const std::string paper = "'" DYNAV_EXE "' paper --no-figures --quiet --out " + Quote(dir / "m");
  const std::string script = "cd '" DYNAV_SOURCE_DIR "' && mount --bind " + Quote(dir / "m") + " " +
                             Quote(dir / "m") + " && " + paper + " --runs 3 --seed 7 && " + paper + " --runs 2";
  std::ofstream(dir / "mount.sh") << script << "\n";
  ASSERT_EQ(std::system(("unshare -m sh " + Quote(dir / "mount.sh") + " >/dev/null").c_str()), 0);
  ASSERT_EQ(RunDynav("paper --no-figures --quiet --runs 2 --out " + Quote(dir / "whole")).status, 0);
  // The second set replaced the first whole, and nothing hidden is left in it.
  EXPECT_EQ(testing::Outputs(dir / "m"), testing::Outputs(dir / "whole"));
  EXPECT_EQ(Snapshot(dir / "m").size(), Snapshot(dir / "whole").size());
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
