// dynav check, run as a program: every malformed world is one clear error
// line and exit status 2; the paper worlds pass.
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_runner.h"

namespace {

namespace fs = std::filesystem;

struct Result {
  int status = -1;
  std::string output;
};

// What one stream of `dynav ARGS` printed, and the exit status.
Result Stderr(const std::string& args) {
  const auto r = dynav::testing::RunDynav(args);
  return {r.status, r.err};
}
Result Stdout(const std::string& args) {
  const auto r = dynav::testing::RunDynav(args);
  return {r.status, r.out};
}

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
    const Result result = Stderr("check '" + file.string() + "'");
    EXPECT_EQ(result.status, 2);
    const std::vector<std::string> lines = Lines(result.output);
    ASSERT_EQ(lines.size(), 1u) << result.output;
    EXPECT_NE(lines[0].find(": error: "), std::string::npos) << lines[0];
    const std::string expected = ExpectedError(file);
    EXPECT_EQ(lines[0].rfind(expected.empty() ? file.string() : expected, 0), 0u) << lines[0];
  }
}

TEST(CheckCommand, MalformedWorldsPrintNothingOnStdout) {
  const Result result = Stdout("check '" + (kMalformed / "unknown_key.yaml").string() + "'");
  EXPECT_EQ(result.status, 2);
  EXPECT_EQ(result.output, "");
}

TEST(CheckCommand, PaperWorldsPass) {
  std::string args = "check";
  const std::vector<fs::path> files = Files(kPaper, ".yaml");
  ASSERT_EQ(files.size(), 4u);
  for (const fs::path& file : files) args += " '" + file.string() + "'";
  const Result result = Stdout(args);
  EXPECT_EQ(result.status, 0);
  const std::vector<std::string> lines = Lines(result.output);
  ASSERT_EQ(lines.size(), 4u) << result.output;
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
  const Result result = Stdout(args);
  EXPECT_EQ(result.status, 0) << result.output;
  EXPECT_EQ(Lines(result.output).size(), count) << result.output;
}

TEST(CheckCommand, ChecksEveryFileAndFailsIfAnyIsBad) {
  const std::string good = (kPaper / "table1-sparse.yaml").string();
  const std::string bad = (kMalformed / "nan_radius.yaml").string();
  const std::string args = "check '" + bad + "' '" + good + "'";
  const Result out = Stdout(args);
  EXPECT_EQ(out.status, 2);
  EXPECT_EQ(out.output.rfind("OK " + good, 0), 0u) << out.output;
  const Result err = Stderr(args);
  EXPECT_EQ(Lines(err.output).size(), 1u) << err.output;
}

TEST(CheckCommand, UnreadableFile) {
  const Result result = Stderr("check /nonexistent/world.yaml");
  EXPECT_EQ(result.status, 2);
  EXPECT_EQ(result.output,
            "/nonexistent/world.yaml: error: cannot read world file: No such file or directory\n");
}

TEST(CheckCommand, UsageAndHelp) {
  EXPECT_EQ(Stderr("check").status, 2);
  const Result help = Stdout("check --help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.output.find("usage: dynav check WORLD.yaml..."), std::string::npos);
}

}  // namespace
