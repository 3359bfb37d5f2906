// LoadWorld with overrides (dynav sweep --vary): the key is set before the
// loader reads the document, so every check of a world file applies, and
// errors point at the file's key and name the override.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "dynav/input_error.h"
#include "dynav/world_loader.h"
#include "dynav/world_writer.h"
#include "plan/apf_planner.h"

namespace dynav {
namespace {

namespace fs = std::filesystem;

const std::string kTableOnePath = DYNAV_SOURCE_DIR "/worlds/paper/table1-sparse.yaml";

std::string ErrorOf(const std::vector<WorldOverride>& overrides, const std::string& path = kTableOnePath) {
  try {
    LoadWorld(path, overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(WorldOverridesTest, SetsOnlyTheGivenKey) {
  const WorldDef file = LoadWorld(kTableOnePath);
  const WorldDef seven = LoadWorld(kTableOnePath, {{"obstacles.count", "7", "--vary"}});
  EXPECT_EQ(seven.obstacles.count, 7);
  const FieldDifference d = FirstDifference(file, seven);
  EXPECT_EQ(d.name, "obstacles.count");
  EXPECT_EQ(d.a, "5");
  EXPECT_EQ(d.b, "7");
  // The file's own value given again changes nothing.
  EXPECT_TRUE(FirstDifference(file, LoadWorld(kTableOnePath, {{"obstacles.count", "5", "--vary"}})).name.empty());
  const WorldDef b = LoadWorld(kTableOnePath, {{"planners.B.influence_radius", "4.5", "--vary"},
                                           {"obstacles.speed", "uniform", "--vary"}});
  EXPECT_EQ(b.planners[1].Params<ApfParams>().influence_radius, 4.5);
  EXPECT_EQ(b.obstacles.speed, SpeedMode::kUniform);
}

TEST(WorldOverridesTest, CreatesKeysAndMapsTheFileLeavesOut) {
  const fs::path path = fs::temp_directory_path() / ("dynav-overrides-" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(path) << "name: bare\narena: {width: 30, height: 30}\nrobot: {start: [1, 1], goal: [28, 28]}\n";
  const WorldDef world = LoadWorld(path.string(), {{"physics.substeps", "8", "--vary"},
                                                   {"robot.goal_tolerance", "2.5", "--vary"}});
  EXPECT_EQ(world.physics.substeps, 8);
  EXPECT_EQ(world.robot.goal_tolerance, 2.5);
  fs::remove(path);
}

TEST(WorldOverridesTest, SetsTheSensorsNestedKeys) {
  const WorldDef world = LoadWorld(kTableOnePath, {{"robot.sensor.type", "fov", "--vary"},
                                                   {"robot.sensor.fov", "90", "--vary"},
                                                   {"robot.sensor.noise.position", "0.5", "--vary"},
                                                   {"robot.sensor.latency", "2", "--vary"}});
  EXPECT_EQ(world.robot.sensor.type, SensorType::kFov);
  EXPECT_EQ(world.robot.sensor.fov, 90.0);
  EXPECT_EQ(world.robot.sensor.noise_position, 0.5);
  EXPECT_EQ(world.robot.sensor.latency, 2);
  // The paper worlds give every planner sensing_radius 15, which stays.
  EXPECT_EQ(LoadWorld(kTableOnePath, {{"robot.sensor.radius", "40", "--vary"}}).planners[0].sensing.sensing_radius,
            15.0);
}

TEST(WorldOverridesTest, ABadValueIsReportedAtItsKeyNamingTheOverride) {
  // obstacles.count is on line 13, column 3 of table1-sparse.yaml.
  EXPECT_EQ(ErrorOf({{"obstacles.count", "abc", "--vary"}}),
            kTableOnePath + ":13:3: error: obstacles.count: expected an integer, got 'abc' (obstacles.count=abc from --vary)");
  // A check across keys still applies: 30 obstacles at speed 3 exceed Box2D's clamp.
  const std::string fast = ErrorOf({{"obstacles.count", "30", "--vary"}, {"obstacles.max_speed", "3", "--vary"}});
  EXPECT_NE(fast.find("raise physics.substeps"), std::string::npos) << fast;
  EXPECT_NE(fast.find("(obstacles.count=30, obstacles.max_speed=3 from --vary)"), std::string::npos) << fast;
}

TEST(WorldOverridesTest, AnUnknownKeyGetsTheLoadersSuggestion) {
  // A new key has no place of its own: the error names its map's (obstacles:, line 12).
  EXPECT_EQ(ErrorOf({{"obstacles.cout", "5", "--vary"}}),
            kTableOnePath + ":12:1: error: unknown key 'cout' in obstacles; did you mean 'count'? "
                        "(obstacles.cout=5 from --vary)");
}

TEST(WorldOverridesTest, APathThroughAValueThatIsNoMapIsAnError) {
  const std::string error = ErrorOf({{"robot.start.x", "3", "--vary"}});
  EXPECT_NE(error.find(":11:9: error: robot.start is not a map"), std::string::npos) << error;
  EXPECT_NE(ErrorOf({{"obstacles..count", "3", "--vary"}}).find("has an empty part"), std::string::npos);
}

}  // namespace
}  // namespace dynav
