// ValidateWorld on worlds built in code: each bound names its field.
#include "dynav/validate_world.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include "dynav/input_error.h"
#include "dynav/world_loader.h"
#include "sim_fixtures.h"
#include "plan/apf_planner.h"

namespace dynav {
namespace {

TEST(ValidateWorldTest, ShippedAndFixtureWorldsPass) {
  int count = 0;
  for (const char* folder : {"worlds", "worlds/paper", "worlds/scale"})
    for (const auto& entry : std::filesystem::directory_iterator(std::string(DYNAV_SOURCE_DIR) + "/" + folder))
      if (entry.path().extension() == ".yaml") {
        EXPECT_NO_THROW(ValidateWorld(LoadWorld(entry.path().string()))) << entry.path();
        ++count;
      }
  EXPECT_GE(count, 8);
  EXPECT_NO_THROW(ValidateWorld(testing::OpenArena()));
  EXPECT_NO_THROW(ValidateWorld(testing::CorridorScene(Vec2(40.5, 50.5), Vec2(-1, 0))));
}

void ExpectInvalid(const std::function<void(WorldDef*)>& change, const std::string& message) {
  WorldDef world = testing::OpenArena();
  change(&world);
  try {
    ValidateWorld(world);
    ADD_FAILURE() << "no error, expected: " << message;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "test-open.yaml");
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(e.message(), message);
  }
}

TEST(ValidateWorldTest, EachBoundNamesItsField) {
  ExpectInvalid([](WorldDef* w) { w->name = "a/b"; },
                "name: 'a/b' is not a safe name (use letters, digits, '.', '_' and '-', not starting with '.')");
  ExpectInvalid([](WorldDef* w) { w->max_ticks = 0; }, "max_ticks: must be in [1, 1000000], got 0");
  ExpectInvalid([](WorldDef* w) { w->physics.substeps = 65; }, "physics.substeps: must be in [1, 64], got 65");
  ExpectInvalid([](WorldDef* w) { w->robot.start = Cell{200, 1}; },
                "robot.start: [200, 1] lies outside the arena");
  ExpectInvalid([](WorldDef* w) { w->robot.goal = w->robot.start; }, "robot.goal: the goal [1, 1] equals the start");
  ExpectInvalid([](WorldDef* w) { w->robot.radius = 2.0; },
                "robot.start: the robot's disk on [1, 1] reaches out of the arena");
  ExpectInvalid([](WorldDef* w) { w->arena.blocked.assign(7, 0); },
                "arena.blocked: holds 7 cells, the arena 10000");
  ExpectInvalid([](WorldDef* w) { w->planners[1].MutableParams<ApfParams>().opposite_discount = 0; },
                "planners.B.opposite_discount: must be in (0, 1], got 0");
  ExpectInvalid([](WorldDef* w) { w->planners[0].sensing.sensing_radius = -1; },
                "planners.A.sensing_radius: must be > 0, got -1");
  ExpectInvalid([](WorldDef* w) { w->planners[1].name = "A"; }, "planners.A: is named twice");
  ExpectInvalid([](WorldDef* w) { w->planners[0].type = "nobody"; },
                "planners.A.type: 'nobody' is not a registered planner type");
  ExpectInvalid([](WorldDef* w) { w->obstacles.count = 100, w->obstacles.max_speed = 1; },
                "obstacles.max_speed: 100 obstacles at speed 1 can reach 10 units per tick between them (the "
                "kinetic-energy bound sqrt(sum m v^2 / m_min)); Box2D clamps a body to 2 units per step for "
                "good, and with physics.substeps 4 the bound plus 5 % must stay within 7.619047619: raise "
                "physics.substeps to 6 or more, or lower the speeds or the count (docs/MODEL.md, \"Speed\")");
  ExpectInvalid(
      [](WorldDef* w) {
        w->obstacles.has_list = true;
        w->obstacles.list = {ObstacleSpec{Vec2(50, 50), Vec2(0, 0), 1.5}, ObstacleSpec{Vec2(51, 50), Vec2(0, 0), 1.5}};
      },
      "obstacles.list[1]: overlaps obstacles.list[0]");
}

}  // namespace
}  // namespace dynav
