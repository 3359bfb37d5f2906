// dynav check, run as a program: every malformed world is one clear error
// line and exit status 2; the paper worlds pass.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "cli_runner.h"
#include "dynav/movingai.h"

namespace {

namespace fs = std::filesystem;

using dynav::testing::CliResult;
using dynav::testing::RunDynav;

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<fs::path> Files(const fs::path& folder, const std::string& extension) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.path().extension() == extension) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

// A malformed world may say what its error line starts with on its first
// line: "# expect: :LINE:COL: error: ..." for an error in the world file (the
// text after its name), or "# expect-in: NAME:LINE:COL: error: ..." for one in
// the file NAME beside it (a bad map).
std::string ExpectedError(const fs::path& file) {
  std::ifstream in(file);
  std::string first;
  std::getline(in, first);
  for (const std::string marker : {"# expect: ", "# expect-in: "}) {
    if (first.rfind(marker, 0) != 0) continue;
    const std::string rest = first.substr(marker.size());
    return marker == "# expect: " ? file.string() + rest : (file.parent_path() / rest).string();
  }
  return "";
}

const fs::path kMalformed = fs::path(DYNAV_SOURCE_DIR) / "tests" / "malformed";
const fs::path kPaper = fs::path(DYNAV_SOURCE_DIR) / "worlds" / "paper";

TEST(CheckCommand, EveryMalformedWorldIsOneErrorLine) {
  const std::vector<fs::path> files = Files(kMalformed, ".yaml");
  ASSERT_GE(files.size(), 20u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.filename().string());
    const CliResult result = RunDynav("check '" + file.string() + "'");
    EXPECT_EQ(result.status, 2);
    const std::vector<std::string> lines = Lines(result.err);
    ASSERT_EQ(lines.size(), 1u) << result.err;
    EXPECT_NE(lines[0].find(": error: "), std::string::npos) << lines[0];
    const std::string expected = ExpectedError(file);
    EXPECT_EQ(lines[0].rfind(expected.empty() ? file.string() : expected, 0), 0u) << lines[0];
  }
}

TEST(CheckCommand, MalformedWorldsPrintNothingOnStdout) {
  const CliResult result = RunDynav("check '" + (kMalformed / "unknown_key.yaml").string() + "'");
  EXPECT_EQ(result.status, 2);
  EXPECT_EQ(result.out, "");
}

TEST(CheckCommand, PaperWorldsPass) {
  std::string args = "check";
  const std::vector<fs::path> files = Files(kPaper, ".yaml");
  ASSERT_EQ(files.size(), 4u);
  for (const fs::path& file : files) args += " '" + file.string() + "'";
  const CliResult result = RunDynav(args);
  EXPECT_EQ(result.status, 0);
  const std::vector<std::string> lines = Lines(result.out);
  ASSERT_EQ(lines.size(), 4u) << result.out;
  EXPECT_EQ(lines[0], "OK " + files[0].string() +
                          " (table1-sparse, 100x100, 5 obstacles, planners A,B,C,O)");
  EXPECT_NE(lines[3].find("table4-dense, 100x100, 10 obstacles"), std::string::npos);
}

// Every world the repository ships, not only the paper's, stays loadable.
TEST(CheckCommand, EveryShippedWorldPasses) {
  const fs::path root(DYNAV_SOURCE_DIR);
  std::string args = "check";
  size_t count = 0;
  for (const fs::path folder : {root / "worlds", root / "worlds" / "scale", root / "bench" / "worlds"}) {
    for (const fs::path& file : Files(folder, ".yaml")) {
      args += " '" + file.string() + "'";
      ++count;
    }
  }
  ASSERT_GE(count, 10u);
  const CliResult result = RunDynav(args);
  EXPECT_EQ(result.status, 0) << result.out;
  EXPECT_EQ(Lines(result.out).size(), count) << result.out;
}

TEST(CheckCommand, ChecksEveryFileAndFailsIfAnyIsBad) {
  const std::string good = (kPaper / "table1-sparse.yaml").string();
  const std::string bad = (kMalformed / "nan_radius.yaml").string();
  const std::string args = "check '" + bad + "' '" + good + "'";
  const CliResult result = RunDynav(args);
  EXPECT_EQ(result.status, 2);
  EXPECT_EQ(result.out.rfind("OK " + good, 0), 0u) << result.out;
  EXPECT_EQ(Lines(result.err).size(), 1u) << result.err;
}

TEST(CheckCommand, UnreadableFile) {
  const CliResult result = RunDynav("check /nonexistent/world.yaml");
  EXPECT_EQ(result.status, 2);
  EXPECT_EQ(result.err,
            "/nonexistent/world.yaml: error: cannot read world file: No such file or directory\n");
}

// Issue 26: /dev/zero grew to 2 GB before failing and a FIFO blocked for
// ever. `timeout` turns a hang into a failure here.
TEST(CheckCommand, AWorldThatIsNoRegularFileIsOneLineAtOnce) {
  const auto dir = dynav::testing::FreshTempDir("special-world");
  const std::string fifo = (dir / "fifo.yaml").string();
  ASSERT_EQ(mkfifo(fifo.c_str(), 0644), 0);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {fifo, "a FIFO"}, {"/dev/zero", "a device"}, {"/dev/urandom", "a device"}, {dir.string(), "a folder"}};
  for (const auto& [path, kind] : cases) {
    const CliResult result = RunDynav("check '" + path + "'", "timeout 20");
    EXPECT_EQ(result.status, 2) << path;
    EXPECT_EQ(result.err, path + ": error: cannot read world file: it is " + kind + ", not a regular file\n");
  }
}

TEST(CheckCommand, AMapThatIsNoRegularFileOrTooLongIsOneLineAtOnce) {
  const auto dir = dynav::testing::FreshTempDir("special-map");
  ASSERT_EQ(mkfifo((dir / "fifo.map").c_str(), 0644), 0);
  {
    // Sparse: the size alone must refuse it, before any read.
    std::ofstream big(dir / "big.map");
    big << "type octile\nheight 4096\nwidth 4096\nmap\n";
  }
  std::filesystem::resize_file(dir / "big.map", dynav::kMaxMovingAiFileBytes + 1);
  for (const char* map : {"fifo.map", "big.map", "/dev/zero"}) {
    std::ofstream(dir / "w.yaml") << "name: w\narena: {map: " << map << "}\n";
    const CliResult result = RunDynav("check '" + (dir / "w.yaml").string() + "'", "timeout 20");
    EXPECT_EQ(result.status, 2) << map;
    EXPECT_EQ(Lines(result.err).size(), 1u) << result.err;
    EXPECT_NE(result.err.find(std::string(map) == "big.map" ? "bytes, more than the" : "not a regular file"),
              std::string::npos) << result.err;
  }
}

TEST(CheckCommand, UsageAndHelp) {
  EXPECT_EQ(RunDynav("check").status, 2);
  const CliResult help = RunDynav("check --help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("usage: dynav check WORLD.yaml..."), std::string::npos);
}

}  // namespace
