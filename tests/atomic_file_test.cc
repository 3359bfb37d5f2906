#include "dynav/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace dynav {
namespace {

namespace fs = std::filesystem;

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("dynav_atomic_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string Read(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  // Every entry of a folder, so a stray temporary shows up.
  static std::vector<std::string> Entries(const fs::path& folder) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(folder))
      names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  fs::path dir_;
};

// Makes writes beyond `bytes` fail with EFBIG, as a full disk would, for the
// lifetime of the object.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &saved_);
    old_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit limit = saved_;
    limit.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &limit);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &saved_);
    std::signal(SIGXFSZ, old_handler_);
  }

 private:
  rlimit saved_{};
  void (*old_handler_)(int) = nullptr;
};

TEST_F(AtomicFileTest, WritesAndReplaces) {
  const fs::path path = dir_ / "runs.csv";
  WriteFileAtomic(path.string(), "first\n");
  EXPECT_EQ(Read(path), "first\n");
  WriteFileAtomic(path.string(), "second\n");
  EXPECT_EQ(Read(path), "second\n");
  EXPECT_EQ(Entries(dir_), std::vector<std::string>{"runs.csv"});
}

// What writers killed before their rename leave beside a path (named as the
// CI's kill-resume trial found one: ..table1-sparse.journal.tmp.KdELf8) is
// removed; the path itself, other files' temporaries and other names stay.
TEST_F(AtomicFileTest, LeftoverTemporariesOfAPathAreRemovedAndNothingElse) {
  const fs::path path = dir_ / ".w.journal";
  WriteFileAtomic(path.string(), "rows\n");
  for (const char* name : {"..w.journal.tmp.Ab3dEf", "..w.journal.tmp.Zz9yX0", ".other.tmp.Ab3dEf",
                           "..w.journal.tmp.short", "notes.txt"})
    std::ofstream(dir_ / name) << "x";
  RemoveLeftoverTemporaries(path.string());
  EXPECT_EQ(Entries(dir_),
            (std::vector<std::string>{"..w.journal.tmp.short", ".other.tmp.Ab3dEf", ".w.journal", "notes.txt"}));
  EXPECT_EQ(Read(path), "rows\n");
}

TEST_F(AtomicFileTest, FailureInAnUnwritableFolderNamesThePath) {
  // Running as root ignores permission bits, so make the "folder" a file.
  WriteFileAtomic((dir_ / "plain").string(), "x");
  const std::string path = (dir_ / "plain" / "summary.md").string();
  try {
    WriteFileAtomic(path, "text");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("Not a directory"), std::string::npos) << e.what();
  }
  EXPECT_EQ(Entries(dir_), std::vector<std::string>{"plain"});
}

TEST_F(AtomicFileTest, FailedWriteLeavesOldContentAndNoTemporary) {
  const fs::path path = dir_ / "runs.csv";
  WriteFileAtomic(path.string(), "old\n");
  {
    FileSizeLimit limit(4096);
    EXPECT_THROW(WriteFileAtomic(path.string(), std::string(100000, 'x')), std::runtime_error);
  }
  EXPECT_EQ(Read(path), "old\n");  // never a partial file
  EXPECT_EQ(Entries(dir_), std::vector<std::string>{"runs.csv"});
}

TEST_F(AtomicFileTest, FileSetAppearsWhole) {
  const fs::path out = dir_ / "out" / "table1";
  WriteFilesAtomic(out.string(), {{"runs.csv", "r\n"}, {"summary.md", "# s\n"}});
  EXPECT_EQ(Entries(out), (std::vector<std::string>{"runs.csv", "summary.md"}));
  EXPECT_EQ(Read(out / "summary.md"), "# s\n");
}

TEST_F(AtomicFileTest, FileSetFailureLeavesNothing) {
  const fs::path out = dir_ / "table1";
  {
    FileSizeLimit limit(4096);
    EXPECT_THROW(WriteFilesAtomic(out.string(), {{"runs.csv", "small\n"},
                                                 {"summary.md", std::string(100000, 'x')}}),
                 std::runtime_error);
  }
  EXPECT_FALSE(fs::exists(out));     // neither file
  EXPECT_TRUE(Entries(dir_).empty());  // and no staging folder
}

TEST_F(AtomicFileTest, FileSetFolderThatCannotBeCreated) {
  WriteFileAtomic((dir_ / "plain").string(), "x");
  EXPECT_THROW(WriteFilesAtomic((dir_ / "plain" / "sub").string(), {{"a", "b"}}),
               std::runtime_error);
  EXPECT_EQ(Entries(dir_), std::vector<std::string>{"plain"});
}

}  // namespace
}  // namespace dynav
