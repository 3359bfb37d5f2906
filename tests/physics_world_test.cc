#include "physics/physics_world.h"

#include <gtest/gtest.h>

#include "dynav/simulation.h"
#include "sim_fixtures.h"

namespace dynav {
namespace {

struct EnergyCase {
  int count;
  double speed;
  int substeps;
};

// Elastic, frictionless bounces off walls and each other conserve kinetic
// energy, and the walls keep every obstacle inside the arena.
TEST(PhysicsWorldTest, EnergyIsConservedAndObstaclesStayInside) {
  for (const EnergyCase& c : {EnergyCase{5, 1.0, 4}, EnergyCase{10, 1.0, 4}, EnergyCase{5, 2.0, 4},
                              EnergyCase{10, 2.0, 4}, EnergyCase{10, 2.0, 8}, EnergyCase{40, 2.0, 4}}) {
    WorldDef world = testing::TableOneLike();
    world.obstacles.count = c.count;
    world.obstacles.max_speed = c.speed;
    world.physics.substeps = c.substeps;
    for (int run = 0; run < 3; ++run) {
      PhysicsWorld physics(world, PlaceObstacles(world, run));
      const double e0 = physics.ObstacleKineticEnergy();
      std::vector<ObstacleState> states;
      double worst_drift = 0.0, worst_escape = 0.0;
      for (int tick = 0; tick < 2000; ++tick) {
        for (int s = 0; s < c.substeps; ++s) physics.Step(1.0 / c.substeps);
        worst_drift = std::max(worst_drift, std::abs(physics.ObstacleKineticEnergy() / e0 - 1.0));
        physics.GetObstacles(&states);
        for (const ObstacleState& o : states) {
          worst_escape = std::max({worst_escape, o.radius - o.position.x(), o.radius - o.position.y(),
                                   o.position.x() + o.radius - world.arena.width,
                                   o.position.y() + o.radius - world.arena.height});
        }
      }
      EXPECT_LT(worst_drift, 1e-3) << c.count << " obstacles at " << c.speed << ", run " << run;
      // Box2D lets contacts overlap by its linear slop (0.005) at most.
      EXPECT_LT(worst_escape, 0.01) << c.count << " obstacles at " << c.speed << ", run " << run;
    }
  }
}

TEST(PhysicsWorldTest, MergedRectanglesCoverExactlyTheBlockedCells) {
  ArenaDef arena;
  arena.width = 37;
  arena.height = 23;
  arena.blocked.assign(arena.width * arena.height, 0);
  std::uint64_t x = 99;
  for (auto& b : arena.blocked) {
    x = x * 6364136223846793005ull + 1442695040888963407ull;
    b = (x >> 60) < 5;  // about 30% blocked, in clumps of chance
  }
  std::vector<int> cover(arena.blocked.size(), 0);
  const auto rects = MergeBlockedCells(arena);
  for (const CellRect& r : rects)
    for (int y = r.y0; y < r.y1; ++y)
      for (int xx = r.x0; xx < r.x1; ++xx) ++cover[y * arena.width + xx];
  int blocked_count = 0;
  for (size_t i = 0; i < cover.size(); ++i) {
    EXPECT_EQ(cover[i], arena.blocked[i] ? 1 : 0) << i;
    blocked_count += arena.blocked[i];
  }
  EXPECT_LT(static_cast<int>(rects.size()), blocked_count);
}

TEST(PhysicsWorldTest, RobotSensorDoesNotPushObstacles) {
  // An obstacle driving straight through the robot keeps its velocity.
  const WorldDef world = testing::CorridorScene(Vec2(20.5, 50.5), Vec2(-1, 0));
  PhysicsWorld physics(world, world.obstacles.list);
  physics.SetRobot(CellCentre(world.robot.start), Vec2::Zero());
  bool touched = false;
  std::vector<ObstacleState> states;
  for (int s = 0; s < 48; ++s) {  // 12 ticks: through the robot, short of the wall
    physics.Step(0.25);
    touched |= physics.RobotTouchingObstacle();
  }
  physics.GetObstacles(&states);
  EXPECT_TRUE(touched);
  EXPECT_FLOAT_EQ(states[0].velocity.x(), -1.0f);
  EXPECT_FLOAT_EQ(states[0].velocity.y(), 0.0f);
}

}  // namespace
}  // namespace dynav
