#include "physics/physics_world.h"
#include "physics/static_outline.h"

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

// Every loop side separates solid (left) from a free cell (right), and the
// loops together cover every such boundary side exactly once.
TEST(PhysicsWorldTest, StaticOutlinesRunBetweenSolidAndFreeCells) {
  ArenaDef arena;
  arena.width = 37;
  arena.height = 23;
  arena.blocked.assign(arena.width * arena.height, 0);
  std::uint64_t x = 99;
  for (auto& b : arena.blocked) {
    x = x * 6364136223846793005ull + 1442695040888963407ull;
    b = (x >> 60) < 5;  // about 30% blocked, with diagonal pinches by chance
  }
  const auto solid = [&](int cx, int cy) { return !arena.Contains(Cell{cx, cy}) || arena.IsBlocked(Cell{cx, cy}); };
  int boundary_sides = 0;
  for (int cy = 0; cy < arena.height; ++cy)
    for (int cx = 0; cx < arena.width; ++cx)
      if (!solid(cx, cy))
        boundary_sides += solid(cx - 1, cy) + solid(cx + 1, cy) + solid(cx, cy - 1) + solid(cx, cy + 1);
  int traced_sides = 0;
  for (const std::vector<GridCorner>& loop : TraceStaticOutlines(arena)) {
    ASSERT_GE(loop.size(), 4u);
    for (size_t i = 0; i < loop.size(); ++i) {
      const GridCorner a = loop[i], b = loop[(i + 1) % loop.size()];
      ASSERT_TRUE(a.x == b.x || a.y == b.y);  // axis-aligned
      const int dx = (b.x > a.x) - (b.x < a.x), dy = (b.y > a.y) - (b.y < a.y);
      for (GridCorner p = a; !(p == b); p = GridCorner{p.x + dx, p.y + dy}) {
        // The cells left and right of the unit side from p in direction (dx, dy).
        const int mx2 = 2 * p.x + dx, my2 = 2 * p.y + dy;  // twice the side's midpoint
        const int left_x = (mx2 - dy - 1) / 2, left_y = (my2 + dx - 1) / 2;
        const int right_x = (mx2 + dy - 1) / 2, right_y = (my2 - dx - 1) / 2;
        EXPECT_TRUE(solid(left_x, left_y)) << p.x << "," << p.y;
        EXPECT_FALSE(solid(right_x, right_y)) << p.x << "," << p.y;
        ++traced_sides;
      }
    }
  }
  EXPECT_EQ(traced_sides, boundary_sides);
}

}  // namespace
}  // namespace dynav
