// Plugins: the example planner loads from its shared library and runs from
// a world file, through the library and through `dynav run --plugin`; a
// missing file, a library that is no plugin, one of another ABI and one that
// registers nothing are each one clear error.
#include "dynav/plugin.h"

#include <fstream>

#include <gtest/gtest.h>

#include "cli_runner.h"
#include "dynav/input_error.h"
#include "dynav/simulation.h"
#include "dynav/world_loader.h"

namespace dynav {
namespace {

const std::string kPluginDir = DYNAV_PLUGIN_DIR;
const std::string kGreedy = kPluginDir + "/greedy.so";

std::string LoadError(const std::string& path) {
  try {
    LoadPlugin(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PluginTest, TheExamplePlannerRegistersAndRuns) {
  EXPECT_EQ(LoadPlugin(kGreedy), std::vector<std::string>{"greedy"});
  EXPECT_EQ(LoadPlugin(kGreedy), std::vector<std::string>{"greedy"});  // once per path
  const PlannerRegistration* greedy = FindPlannerType("greedy");
  ASSERT_NE(greedy, nullptr);
  EXPECT_EQ(ParamKeys(*greedy), std::vector<std::string>{"patience"});
  const WorldDef world = LoadWorldFromString(
      "arena: {width: 12, height: 12}\n"
      "robot: {start: [1, 1], goal: [9, 5]}\n"
      "obstacles: {count: 0}\n"
      "planners:\n"
      "  G: {type: greedy, patience: 3}\n",
      "greedy.yaml");
  // 3 waits, then 8 moves (diagonal while y differs): reached.
  const RunRecord r = SimulateRun(world, world.planners[0], 0);
  EXPECT_EQ(r.outcome, Outcome::kReached);
  EXPECT_EQ(r.moves, 11);
  EXPECT_NEAR(r.distance, 4 * std::sqrt(2.0) + 4, 1e-12);
  // Its key is checked at the key with the bounds the plugin names.
  try {
    LoadWorldFromString("planners:\n  G: {type: greedy, patience: 2000}\n", "bad.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "bad.yaml:2:31: error: planners.G.patience: must be in [0, 1000], got 2000");
  }
}

TEST(PluginTest, BadPluginsAreOneErrorNamingTheFile) {
  EXPECT_EQ(LoadError(kPluginDir + "/missing.so"), kPluginDir + "/missing.so: error: no such plugin file");
  EXPECT_EQ(LoadError(kPluginDir), kPluginDir + ": error: the plugin is not a regular file");
  EXPECT_EQ(LoadError(kPluginDir + "/not_a_plugin.so"),
            kPluginDir + "/not_a_plugin.so: error: is no dynav plugin: it defines no dynav_plugin_info "
                         "(DYNAV_PLUGIN in dynav/plugin.h)");
  EXPECT_EQ(LoadError(kPluginDir + "/other_abi_plugin.so"),
            kPluginDir + "/other_abi_plugin.so: error: was built for another dynav: plugin ABI " +
                std::to_string(DYNAV_PLUGIN_ABI + 1) + " (this dynav has " + std::to_string(DYNAV_PLUGIN_ABI) +
                "); rebuild it against these headers");
  EXPECT_EQ(LoadError(kPluginDir + "/empty_plugin.so"),
            kPluginDir + "/empty_plugin.so: error: registers no planner type");
  const std::string text_file = ::testing::TempDir() + "/plugin.txt";
  std::ofstream(text_file) << "not a library\n";
  EXPECT_NE(LoadError(text_file).find(text_file + ": error: cannot load the plugin: "), std::string::npos);
}

// A world's plugins: list, relative to the world file, at its entry.
TEST(PluginTest, AWorldsPluginsListLoadsThemFirst) {
  const auto folder = testing::FreshTempDir("plugin-world");
  std::filesystem::copy_file(kGreedy, folder / "greedy.so");
  std::ofstream(folder / "w.yaml") << "arena: {width: 12, height: 12}\n"
                                      "robot: {start: [1, 1], goal: [9, 5]}\n"
                                      "obstacles: {count: 0}\n"
                                      "plugins: [greedy.so]\n"
                                      "planners:\n"
                                      "  G: {type: greedy}\n";
  const WorldDef world = LoadWorld((folder / "w.yaml").string());
  ASSERT_EQ(world.plugins.size(), 1u);
  EXPECT_EQ(world.plugins[0], std::filesystem::absolute(folder / "greedy.so").lexically_normal().string());
  std::ofstream(folder / "bad.yaml") << "plugins: [nothing.so]\n";
  try {
    LoadWorld((folder / "bad.yaml").string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (folder / "bad.yaml").string() + ":1:11: error: plugins[0]: " +
                                         (folder / "nothing.so").string() + ": no such plugin file");
  }
}

// The command line: dynav run --plugin, and the errors' exit code 2.
TEST(PluginTest, DynavRunLoadsAPluginFromTheCommandLine) {
  const auto out = testing::FreshTempDir("plugin-run");
  const testing::CliResult run = testing::RunDynav("run --plugin " + testing::Quote(kGreedy) +
                                                   " examples/greedy_planner/greedy.yaml --runs 3 -q --out " +
                                                   testing::Quote(out));
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string runs = testing::ReadFile(out / "greedy-table1" / "runs.csv");
  EXPECT_NE(runs.find("\ngreedy-table1,G,2,"), std::string::npos) << runs;
  const testing::CliResult without = testing::RunDynav("check examples/greedy_planner/greedy.yaml");
  EXPECT_EQ(without.status, 2);
  EXPECT_NE(without.err.find("planners.G.type: unknown value 'greedy'"), std::string::npos) << without.err;
  const testing::CliResult bad = testing::RunDynav("check --plugin " + testing::Quote(kPluginDir + "/empty_plugin.so") +
                                                   " examples/greedy_planner/greedy.yaml");
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(bad.err, kPluginDir + "/empty_plugin.so: error: registers no planner type\n");
}

// dynav sweep --plugin: every cell plays the plugin's planner.
TEST(PluginTest, DynavSweepLoadsAPluginFromTheCommandLine) {
  const auto out = testing::FreshTempDir("plugin-sweep");
  const testing::CliResult sweep = testing::RunDynav(
      "sweep --plugin " + testing::Quote(kGreedy) +
      " examples/greedy_planner/greedy.yaml --vary obstacles.count=0,2 --runs 2 --no-plots -q --out " +
      testing::Quote(out));
  ASSERT_EQ(sweep.status, 0) << sweep.err;
  const std::string table = testing::ReadFile(out / "sweep.csv");
  size_t rows = 0;
  for (size_t at = table.find(",G,"); at != std::string::npos; at = table.find(",G,", at + 1)) ++rows;
  EXPECT_EQ(rows, 2u) << table;
}

// A plugin cannot cheat: five cells a tick at max_speed 1 ends every run
// invalid, in runs.csv and in a warning, and the robot never moved.
TEST(PluginTest, AnOverLimitCommandFromAPluginEndsTheRunInvalid) {
  const auto folder = testing::FreshTempDir("plugin-cheat");
  std::ofstream(folder / "cheat.yaml") << "name: cheat\nruns: 3\narena: {width: 30, height: 30}\n"
                                          "robot: {start: [1, 1], goal: [20, 1], max_speed: 1}\n"
                                          "obstacles: {count: 0}\n"
                                          "planners:\n  X: {type: five-cells}\n";
  const testing::CliResult run =
      testing::RunDynav("run -q --plugin " + testing::Quote(kPluginDir + "/cheating_plugin.so") + " " +
                        testing::Quote(folder / "cheat.yaml") + " --out " + testing::Quote(folder / "out"));
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.err.find("planner 'X' at run 0, tick 0 commanded (5, 0), outside the robot's max_speed 1"),
            std::string::npos)
      << run.err;
  const std::string runs = testing::ReadFile(folder / "out" / "cheat" / "runs.csv");
  size_t invalid = 0;
  for (size_t at = runs.find(",invalid,"); at != std::string::npos; at = runs.find(",invalid,", at + 1)) ++invalid;
  EXPECT_EQ(invalid, 3u) << runs;
}

}  // namespace
}  // namespace dynav
