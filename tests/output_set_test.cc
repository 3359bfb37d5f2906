// Output sets: a folder's files appear together or not at all, and a failure
// at any phase leaves the old files as they were (the rename phase included,
// with and without RENAME_EXCHANGE).
#include "report/output_set.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <map>

#include "cli_runner.h"
#include "dynav/atomic_file.h"
#include "dynav/input_error.h"

namespace dynav {
namespace {

namespace fs = std::filesystem;
using testing::FreshTempDir;
using testing::ReadFile;
using testing::Snapshot;

std::vector<std::string> Entries(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) { setenv(name, value.c_str(), 1); }
  ~ScopedEnv() { unsetenv(name_); }

 private:
  const char* name_;
};

// The three ways a set is moved in: one atomic exchange, two renames, and
// entry by entry (a mount point).
struct Mode {
  const char* env;
  const char* value;
};
const Mode kModes[] = {{"DYNAV_TEST_NO_EXCHANGE", "0"}, {"DYNAV_TEST_NO_EXCHANGE", "1"}, {"DYNAV_TEST_IN_PLACE", "1"}};

const std::vector<NamedFile> kNewSet = {{"runs.csv", "new rows\n"}, {"summary.md", "# new\n"},
                                        {"figures/A.png", "new png"}};

// The folder after a first write and another command's file beside it.
fs::path OldFolder(const fs::path& dir) {
  const fs::path folder = dir / "world";
  WriteFilesAtomic(folder.string(), {{"runs.csv", "old rows\n"}, {"summary.md", "# old\n"}, {"figures/B.png", "b"},
                                     {"manifest.json", "{}"}});
  WriteFileAtomic((folder / "render.png").string(), "another command's");
  return folder;
}

TEST(OutputSet, NewFolderAppearsWhole) {
  const auto dir = FreshTempDir("set-new");
  WriteFilesAtomic((dir / "out" / "world").string(), kNewSet);
  EXPECT_EQ(Snapshot(dir / "out" / "world", /*list_folders=*/false),
            (std::map<std::string, std::string>{{"runs.csv", "new rows\n"}, {"summary.md", "# new\n"},
                                                {"figures/A.png", "new png"}}));
  EXPECT_EQ(Entries(dir / "out"), std::vector<std::string>{"world"});  // no staging folder left
}

// Issue 26: an earlier experiment's files stayed beside the new set, unlisted.
TEST(OutputSet, ExistingFolderIsReplacedWhole) {
  for (const Mode& mode : kModes) {
    ScopedEnv env(mode.env, mode.value);
    const std::string no_exchange = std::string(mode.env) + "=" + mode.value;
    const auto dir = FreshTempDir("set-replace" + no_exchange);
    const fs::path folder = OldFolder(dir);
    WriteFilesAtomic(folder.string(), kNewSet);
    EXPECT_EQ(Snapshot(folder, /*list_folders=*/false),
              (std::map<std::string, std::string>{{"runs.csv", "new rows\n"}, {"summary.md", "# new\n"},
                                                  {"figures/A.png", "new png"}}))
        << no_exchange;
    EXPECT_EQ(Entries(dir), std::vector<std::string>{"world"});
  }
}

TEST(OutputSet, KeepOldFilesKeepsTheFilesTheSetDoesNotReplace) {
  for (const Mode& mode : kModes) {
    ScopedEnv env(mode.env, mode.value);
    const std::string no_exchange = std::string(mode.env) + "=" + mode.value;
    const auto dir = FreshTempDir("set-keep" + no_exchange);
    const fs::path folder = OldFolder(dir);
    OutputSet set(folder.string(), OutputSet::OldFiles::kKeep);
    for (const NamedFile& file : kNewSet) set.Add(file.name, file.content);
    set.Commit();
    EXPECT_EQ(Snapshot(folder, /*list_folders=*/false), (std::map<std::string, std::string>{{"runs.csv", "new rows\n"},
                                                                     {"summary.md", "# new\n"},
                                                                     {"figures/A.png", "new png"},
                                                                     {"figures/B.png", "b"},
                                                                     {"manifest.json", "{}"},
                                                                     {"render.png", "another command's"}}))
        << no_exchange;
    EXPECT_EQ(Entries(dir), std::vector<std::string>{"world"});
  }
}

TEST(OutputSet, FailureAtEveryPhaseLeavesTheOldFilesAndNoStaging) {
  struct Case {
    const char* phase;
    const char* no_exchange;
    const char* in_place = "0";
  };
  for (const Case c : {Case{"stage", "0"}, Case{"write", "0"}, Case{"sync", "0"}, Case{"link", "0"},
                       Case{"rename", "0"}, Case{"rename", "1"}, Case{"rename-second", "1"},
                       Case{"link", "0", "1"}, Case{"rename", "0", "1"}, Case{"rename-second", "0", "1"}}) {
    const auto dir = FreshTempDir(std::string("set-fail-") + c.phase + c.no_exchange + c.in_place);
    const fs::path folder = OldFolder(dir);
    const auto before = Snapshot(folder);
    {
      ScopedEnv fail("DYNAV_TEST_FAIL_OUTPUT", c.phase);
      ScopedEnv exchange("DYNAV_TEST_NO_EXCHANGE", c.no_exchange);
      ScopedEnv in_place("DYNAV_TEST_IN_PLACE", c.in_place);
      EXPECT_THROW(WriteFilesAtomic(folder.string(), kNewSet), std::runtime_error) << c.phase;
    }
    EXPECT_EQ(Snapshot(folder), before) << c.phase << " no_exchange=" << c.no_exchange << " in_place=" << c.in_place;
    EXPECT_EQ(Entries(dir), std::vector<std::string>{"world"}) << c.phase;
    // A new folder that fails at any of its phases does not appear at all.
    if (std::string(c.phase) == "link" || std::string(c.phase) == "rename-second") continue;  // old folders only
    {
      ScopedEnv fail("DYNAV_TEST_FAIL_OUTPUT", c.phase);
      EXPECT_THROW(WriteFilesAtomic((dir / "fresh").string(), kNewSet), std::runtime_error);
    }
    EXPECT_FALSE(fs::exists(dir / "fresh")) << c.phase;
  }
}

TEST(OutputSet, KilledAtTheRenameLeavesEitherTheOldOrTheNewSet) {
  for (const char* phase : {"sync:exit", "link:exit", "rename:exit"}) {
    const auto dir = FreshTempDir(std::string("set-kill-") + phase);
    const fs::path folder = OldFolder(dir);
    const auto before = Snapshot(folder);
    const pid_t child = fork();
    if (child == 0) {
      setenv("DYNAV_TEST_FAIL_OUTPUT", phase, 1);
      try {
        WriteFilesAtomic(folder.string(), kNewSet);
      } catch (...) {
      }
      _exit(0);  // not reached when the hook ends the process
    }
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 137) << phase;
    EXPECT_EQ(Snapshot(folder), before) << phase;  // a staging folder may be left beside it
  }
}

// Issue 26: a mount point's set is moved in entry by entry. A kill part-way
// leaves a mix, which the next set into the folder undoes before it stages,
// so the folder holds the last whole set again.
TEST(OutputSet, AKilledInPlaceCommitIsUndoneByTheNextSet) {
  for (const char* phase : {"link:exit", "rename:exit", "rename-second:exit"}) {
    const auto dir = FreshTempDir(std::string("set-kill-in-place-") + phase);
    const fs::path folder = OldFolder(dir);
    const auto before = Snapshot(folder);
    const pid_t child = fork();
    if (child == 0) {
      setenv("DYNAV_TEST_FAIL_OUTPUT", phase, 1);
      setenv("DYNAV_TEST_IN_PLACE", "1", 1);
      try {
        WriteFilesAtomic(folder.string(), kNewSet);
      } catch (...) {
      }
      _exit(0);  // not reached when the hook ends the process
    }
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    ASSERT_EQ(WEXITSTATUS(status), 137) << phase;
    if (std::string(phase) == "rename-second:exit") {
      // The old entries are in a hidden folder and one new entry is in place.
      EXPECT_NE(Snapshot(folder), before);
      EXPECT_FALSE(fs::exists(folder / "manifest.json"));
    }
    {
      ScopedEnv in_place("DYNAV_TEST_IN_PLACE", "1");
      OutputSet undo(folder.string());  // dropped uncommitted: it only recovers
    }
    EXPECT_EQ(Snapshot(folder), before) << phase;
    EXPECT_EQ(Entries(dir), std::vector<std::string>{"world"}) << phase;
  }
}

TEST(OutputSet, FilesWrittenStraightIntoStagingAreListedAndMovedIn) {
  const auto dir = FreshTempDir("set-direct");
  OutputSet set((dir / "w").string());
  set.Add("a.txt", "a");
  WriteFileAtomic(set.StagedPath("b.png"), "b");
  EXPECT_EQ(set.StagedFiles(), (std::vector<std::string>{"a.txt", "b.png"}));
  EXPECT_FALSE(fs::exists(dir / "w"));  // nothing before Commit
  set.Commit();
  EXPECT_EQ(ReadFile(dir / "w" / "b.png"), "b");
}

TEST(OutputSet, RefusesAFolderDynavDidNotWrite) {
  const auto dir = FreshTempDir("set-foreign");
  fs::create_directories(dir / "mine");
  WriteFileAtomic((dir / "mine" / "notes.txt").string(), "the user's own");
  const auto before = Snapshot(dir);
  EXPECT_THROW(WriteFilesAtomic((dir / "mine").string(), kNewSet), InputError);
  EXPECT_EQ(Snapshot(dir), before);
  // Empty folders, and folders with a manifest, are dynav's to replace.
  fs::create_directories(dir / "empty");
  EXPECT_NO_THROW(WriteFilesAtomic((dir / "empty").string(), kNewSet));
  fs::create_directories(dir / "rendered");
  WriteFileAtomic((dir / "rendered" / "A-run0.manifest.json").string(), "{}");
  EXPECT_NO_THROW(WriteFilesAtomic((dir / "rendered").string(), kNewSet));
}

// Issue 26: a kill -9 left its staging folder for good.
TEST(OutputSet, ANewSetRemovesTheStagingFoldersOfDeadProcesses) {
  const auto dir = FreshTempDir("set-dead");
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);  // a PID that no process has now
  const fs::path dead = dir / (".w.staging-" + std::to_string(child) + "-abcdef");
  const fs::path alive = dir / (".w.staging-" + std::to_string(getppid()) + "-abcdef");
  const fs::path other = dir / (".v.staging-" + std::to_string(child) + "-abcdef");
  for (const fs::path& p : {dead, alive, other}) fs::create_directories(p / "sub");
  WriteFilesAtomic((dir / "w").string(), kNewSet);
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(alive));  // its process may still commit it
  EXPECT_TRUE(fs::exists(other));  // another target's
}

TEST(OutputSet, UncommittedSetLeavesNothing) {
  const auto dir = FreshTempDir("set-drop");
  { OutputSet set((dir / "w").string()); set.Add("a.txt", "a"); }
  EXPECT_TRUE(Entries(dir).empty());
}

}  // namespace
}  // namespace dynav
