// The world as run: written, read back, it is the same world; the first
// differing key is named.
#include "dynav/world_writer.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "dynav/world_loader.h"
#include "plan/apf_planner.h"

namespace dynav {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> ShippedWorlds() {
  const fs::path root(DYNAV_SOURCE_DIR);
  std::vector<fs::path> files;
  for (const fs::path folder : {root / "worlds", root / "worlds" / "paper", root / "worlds" / "scale",
                                root / "bench" / "worlds"})
    for (const auto& entry : fs::directory_iterator(folder))
      if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  return files;
}

TEST(WorldWriter, EveryShippedWorldReadsBackAsTheSameWorld) {
  const std::vector<fs::path> files = ShippedWorlds();
  ASSERT_GE(files.size(), 20u);
  for (const fs::path& file : files) {
    const WorldDef world = LoadWorld(file.string());
    const std::string text = FormatWorldYaml(world);
    // Read from the same folder, so the map path resolves as in the original.
    const WorldDef again = LoadWorldFromString(text, file.string());
    EXPECT_EQ(FirstDifference(world, again).name, "") << file;
    EXPECT_EQ(FormatWorldYaml(again), text) << file;
    EXPECT_EQ(again.arena.blocked, world.arena.blocked) << file;
  }
}

TEST(WorldWriter, WritesOverridesAndEveryDefault) {
  WorldDef world = LoadWorldFromString("name: w\nobstacles: {count: 2}\n", "inline.yaml");
  world.seed = 5;
  world.runs = 4;
  const std::string text = FormatWorldYaml(world);
  for (const char* line : {"\nseed: 5\n", "\nruns: 4\n", "\n  count: 2\n", "\n  goal_tolerance: 1\n",
                           "\n  B:\n    type: astar-apf\n", "\n  substeps: 4\n"})
    EXPECT_NE(text.find(line), std::string::npos) << line << "\nin\n" << text;
}

TEST(WorldWriter, DoublesKeepEveryBit) {
  WorldDef world = LoadWorldFromString("name: w\n", "inline.yaml");
  world.obstacles.radius = 0.1 + 0.2;  // 0.30000000000000004
  world.planners[1].MutableParams<ApfParams>().opposite_discount = 1.0 / 3.0;
  const WorldDef again = LoadWorldFromString(FormatWorldYaml(world), "inline.yaml");
  EXPECT_EQ(again.obstacles.radius, 0.1 + 0.2);
  EXPECT_EQ(again.planners[1].Params<ApfParams>().opposite_discount, 1.0 / 3.0);
}

TEST(WorldWriter, StringsWithQuotesAndLineBreaksRoundTrip) {
  WorldDef world = LoadWorldFromString("name: w\nreference: {table: I}\n", "inline.yaml");
  world.reference.table = "a \"b\"\\c\nd\te";
  // The loader takes I..IV only, so read the written scalar back as YAML.
  const YAML::Node again = YAML::Load(FormatWorldYaml(world));
  EXPECT_EQ(again["reference"]["table"].as<std::string>(), world.reference.table);
}

TEST(WorldWriter, ListedObstaclesRoundTrip) {
  const WorldDef world = LoadWorldFromString(
      "name: w\nobstacles:\n  list:\n    - {position: [50, 50], velocity: [1, 0]}\n"
      "    - {position: [20.25, 70], velocity: [0, -0.5], radius: 2}\n",
      "inline.yaml");
  const WorldDef again = LoadWorldFromString(FormatWorldYaml(world), "inline.yaml");
  ASSERT_EQ(again.obstacles.list.size(), 2u);
  EXPECT_EQ(again.obstacles.list[1].position.x(), 20.25);
  EXPECT_EQ(again.obstacles.list[1].velocity.y(), -0.5);
  EXPECT_EQ(FirstDifference(world, again).name, "");
}

TEST(WorldWriter, FirstDifferenceNamesTheKey) {
  const WorldDef a = LoadWorldFromString("name: w\n", "inline.yaml");
  WorldDef b = a;
  b.seed = 6;
  const FieldDifference seed = FirstDifference(a, b);
  EXPECT_EQ(seed.name, "seed");
  EXPECT_EQ(seed.a, "1");
  EXPECT_EQ(seed.b, "6");
  b = a;
  b.planners[1].MutableParams<ApfParams>().influence_radius = 9;
  EXPECT_EQ(FirstDifference(a, b).name, "planners.B.influence_radius");
  b = a;
  b.planners.pop_back();
  EXPECT_EQ(FirstDifference(a, b).name, "planners.B.type");
}

TEST(WorldWriter, WorldAsRunKeepsTheSelectedPlannersAndTheirReference) {
  const WorldDef world = LoadWorld(DYNAV_SOURCE_DIR "/worlds/paper/table1-sparse.yaml");
  const WorldDef only_b = WorldAsRun(world, {world.planners[1]}, "");
  ASSERT_EQ(only_b.planners.size(), 1u);
  EXPECT_EQ(only_b.planners[0].name, "B");
  ASSERT_EQ(only_b.reference.rows.size(), 1u);
  EXPECT_EQ(only_b.reference.rows[0].planner, "B");
  // The loader accepts it: no reference row names a missing planner.
  EXPECT_NO_THROW(LoadWorldFromString(FormatWorldYaml(only_b), world.source_path));
}

}  // namespace
}  // namespace dynav
