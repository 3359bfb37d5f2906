// Every command's --help, and dynav --help, against a snapshot in
// tests/help/ (COMMAND.txt, dynav.txt): a change to any help text shows in
// review. After a deliberate change, DYNAV_UPDATE_HELP=1 rewrites the
// snapshots (then read the diff).
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_runner.h"

namespace dynav {
namespace {

namespace fs = std::filesystem;
using testing::ReadFile;
using testing::RunDynav;

const fs::path kSnapshots = fs::path(DYNAV_SOURCE_DIR) / "tests" / "help";

// The command names `dynav --help` lists under "commands:".
std::vector<std::string> ListedCommands(const std::string& help) {
  std::vector<std::string> names;
  std::istringstream in(help);
  bool listing = false;
  for (std::string line; std::getline(in, line);) {
    if (line == "commands:") listing = true;
    else if (listing && line.rfind("  ", 0) == 0) names.push_back(line.substr(2, line.find(' ', 2) - 2));
    else if (listing) break;
  }
  return names;
}

void ExpectSnapshot(const std::string& args, const std::string& snapshot) {
  SCOPED_TRACE("dynav " + args);
  const auto r = RunDynav(args);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const fs::path path = kSnapshots / snapshot;
  if (const char* update = std::getenv("DYNAV_UPDATE_HELP"); update != nullptr && std::string(update) == "1") {
    fs::create_directories(kSnapshots);
    std::ofstream(path, std::ios::binary) << r.out;
    return;
  }
  ASSERT_TRUE(fs::exists(path)) << path << " is missing (DYNAV_UPDATE_HELP=1 writes it)";
  EXPECT_EQ(r.out, ReadFile(path)) << "the help differs from " << path
                                   << " (after a deliberate change: DYNAV_UPDATE_HELP=1 ctest -R HelpText)";
}

TEST(HelpText, TopLevel) {
  ExpectSnapshot("--help", "dynav.txt");
  EXPECT_EQ(RunDynav("-h").out, RunDynav("--help").out);
}

TEST(HelpText, EveryCommand) {
  const std::vector<std::string> commands = ListedCommands(RunDynav("--help").out);
  ASSERT_GE(commands.size(), 8u);
  for (const std::string& command : commands) ExpectSnapshot(command + " --help", command + ".txt");
  // No snapshot of a command that is gone.
  for (const auto& entry : fs::directory_iterator(kSnapshots)) {
    const std::string stem = entry.path().stem().string();
    EXPECT_TRUE(stem == "dynav" || std::find(commands.begin(), commands.end(), stem) != commands.end())
        << entry.path() << " is the snapshot of no command";
  }
}

// Words the help once got wrong.
TEST(HelpText, SaysWhatTheCommandsTake) {
  const std::string top = RunDynav("--help").out;
  for (const char* planner : {"A (A*", "B\n(A*", "C (type predictive", "O (type oracle"})
    EXPECT_NE(top.find(planner), std::string::npos) << planner;
  const std::string render = RunDynav("render --help").out;
  EXPECT_EQ(render.rfind("usage: dynav render WORLD.yaml [--run K] [--planner P] [options]\n", 0), 0u) << render;
  EXPECT_EQ(render.find("WORLD.yaml ..."), std::string::npos) << render;
  for (const char* command : {"plan", "scen"}) {
    const std::string help = RunDynav(std::string(command) + " --help").out;
    EXPECT_NE(help.find("A* heuristic: euclidean or octile (default: euclidean)\n"), std::string::npos) << help;
  }
}

}  // namespace
}  // namespace dynav
