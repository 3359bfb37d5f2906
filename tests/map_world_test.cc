// Worlds on MovingAI maps: obstacles bounce off static cells elastically and
// never sink into them, spawns and the robot stay in free space. Overlaps are
// measured with this file's own disk-versus-square distance, not the
// simulator's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "dynav/movingai.h"
#include "dynav/simulation.h"
#include "dynav/world_loader.h"
#include "physics/physics_world.h"
#include "sim_fixtures.h"
#include "trace_reader.h"

namespace dynav {
namespace {

const char* const kMapWorlds[] = {"maps-den312d", "maps-room-64-64-8", "maps-random-64-64-10"};

WorldDef LoadMapWorld(const std::string& name) {
  return LoadWorld(std::string(DYNAV_SOURCE_DIR) + "/worlds/" + name + ".yaml");
}

// How deep a disk reaches into the unit square of cell (x, y); <= 0 when it
// does not overlap. Outside the square: radius minus the distance to it;
// inside: radius plus the distance to the nearest side.
double DepthIntoCell(double cx, double cy, double r, int x, int y) {
  const double dx = std::max({x - cx, 0.0, cx - (x + 1)});
  const double dy = std::max({y - cy, 0.0, cy - (y + 1)});
  if (dx > 0 || dy > 0) return r - std::hypot(dx, dy);
  return r + std::min({cx - x, x + 1 - cx, cy - y, y + 1 - cy});
}

// Deepest overlap of a disk with any blocked cell (-inf when it meets none).
double DepthIntoStatic(const ArenaDef& arena, double cx, double cy, double r) {
  double deepest = -INFINITY;
  for (int y = static_cast<int>(std::floor(cy - r)) - 1; y <= cy + r + 1; ++y)
    for (int x = static_cast<int>(std::floor(cx - r)) - 1; x <= cx + r + 1; ++x)
      if (arena.Contains(Cell{x, y}) && arena.IsBlocked(Cell{x, y}))
        deepest = std::max(deepest, DepthIntoCell(cx, cy, r, x, y));
  return deepest;
}

// How far a disk sticks out of the arena (<= 0 when inside).
double Escape(const ArenaDef& arena, double cx, double cy, double r) {
  return std::max({r - cx, r - cy, cx + r - arena.width, cy + r - arena.height});
}

// An open 100 x 100 arena whose cells in [x0, x1) x [y0, y1) are blocked.
WorldDef ArenaWithBlock(int x0, int y0, int x1, int y1) {
  WorldDef world = testing::OpenArena();
  world.arena.blocked.assign(static_cast<size_t>(world.arena.width) * world.arena.height, 0);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) world.arena.blocked[static_cast<size_t>(y) * world.arena.width + x] = 1;
  return world;
}

// Runs one obstacle for ticks ticks and returns its final state.
ObstacleState Fly(const WorldDef& world, const ObstacleSpec& obstacle, int ticks) {
  PhysicsWorld physics(world, {obstacle});
  const int substeps = world.physics.substeps;
  for (int s = 0; s < ticks * substeps; ++s) physics.Step(1.0 / substeps);
  std::vector<ObstacleState> states;
  physics.GetObstacles(&states);
  return states[0];
}

TEST(MapWorldTest, WorldsOnMapsLoadWithTheMapsSize) {
  const WorldDef den = LoadMapWorld("maps-den312d");
  EXPECT_EQ(den.arena.width, 65);
  EXPECT_EQ(den.arena.height, 81);
  const MovingAiMap map = LoadMovingAiMap(den.arena.map_resolved_path);
  EXPECT_EQ(den.arena.blocked, map.arena_blocked);
  const WorldDef room = LoadMapWorld("maps-room-64-64-8");
  EXPECT_EQ(room.arena.width, 64);
  EXPECT_EQ(room.arena.height, 64);
}

TEST(MapWorldTest, HeadOnObstacleReflectsOffAStaticBlock) {
  const WorldDef world = ArenaWithBlock(50, 40, 55, 60);
  const ObstacleState after = Fly(world, ObstacleSpec{Vec2(40.0, 50.0), Vec2(1, 0), 1.0}, 20);
  EXPECT_NEAR(after.velocity.x(), -1.0, 1e-4);
  EXPECT_NEAR(after.velocity.y(), 0.0, 1e-4);
  // Reflected at x = 49 (the face minus the radius), 9 units out and 11 back.
  EXPECT_NEAR(after.position.x(), 38.0, 0.02);
}

TEST(MapWorldTest, ObliqueBouncesOffEveryFaceKeepTheTangentialVelocity) {
  const WorldDef world = ArenaWithBlock(50, 40, 55, 60);
  struct Shot {
    Vec2 from, velocity, reflected;
  };
  const double c = std::sqrt(0.5);
  const Shot shots[] = {
      {Vec2(44.0, 46.0), Vec2(c, c), Vec2(-c, c)},      // left face
      {Vec2(61.0, 46.0), Vec2(-c, c), Vec2(c, c)},      // right face
      {Vec2(49.0, 34.0), Vec2(c, c), Vec2(c, -c)},      // bottom face
      {Vec2(49.0, 66.0), Vec2(c, -c), Vec2(c, c)},      // top face
      {Vec2(47.0, 42.0), Vec2(0.28, 0.96), Vec2(-0.28, 0.96)},  // shallow, on the left face
  };
  for (const Shot& shot : shots) {
    const ObstacleState after = Fly(world, ObstacleSpec{shot.from, shot.velocity, 1.0}, 12);
    EXPECT_NEAR(after.velocity.x(), shot.reflected.x(), 1e-4) << shot.from.transpose();
    EXPECT_NEAR(after.velocity.y(), shot.reflected.y(), 1e-4) << shot.from.transpose();
  }
}

// A flat face next to a ragged one (every other row sticks out on the far
// side, which split the face into 60 rectangles when cells were merged into
// boxes): a disk grazing it must reflect exactly, wherever it hits.
TEST(MapWorldTest, SeamsAlongAFlatFaceDoNotDeflect) {
  WorldDef world = ArenaWithBlock(50, 20, 51, 80);
  for (int y = 20; y < 80; y += 2) world.arena.blocked[static_cast<size_t>(y) * world.arena.width + 49] = 1;
  for (double vx : {-0.05, -0.1, -0.2, -0.4}) {
    for (double offset : {0.0, 0.25, 0.5, 0.75}) {
      const Vec2 v(vx, std::sqrt(1 - vx * vx));
      // Hits the face x = 51 near y = 50 + offset, then flies 10 ticks more.
      const double t_hit = 10.0;
      const Vec2 from(52.0 - vx * t_hit, 50.0 + offset - v.y() * t_hit);
      const ObstacleState after = Fly(world, ObstacleSpec{from, v, 1.0}, 20);
      EXPECT_NEAR(after.velocity.x(), -vx, 1e-4) << "vx " << vx << " offset " << offset;
      EXPECT_NEAR(after.velocity.y(), v.y(), 1e-4) << "vx " << vx << " offset " << offset;
    }
  }
}

TEST(MapWorldTest, EnergyIsConservedAndStaticCellsAreNotEntered) {
  for (const char* name : kMapWorlds) {
    const WorldDef world = LoadMapWorld(name);
    const int substeps = world.physics.substeps;
    double worst_drift = 0.0, worst_depth = -INFINITY, worst_escape = -INFINITY;
    for (int run = 0; run < 3; ++run) {
      PhysicsWorld physics(world, PlaceObstacles(world, run));
      const double e0 = physics.ObstacleKineticEnergy();
      std::vector<ObstacleState> states;
      for (int step = 0; step < 2000 * substeps; ++step) {
        physics.Step(1.0 / substeps);
        physics.GetObstacles(&states);
        for (const ObstacleState& o : states) {
          worst_depth = std::max(worst_depth, DepthIntoStatic(world.arena, o.position.x(), o.position.y(), o.radius));
          worst_escape = std::max(worst_escape, Escape(world.arena, o.position.x(), o.position.y(), o.radius));
        }
        if ((step + 1) % substeps == 0)
          worst_drift = std::max(worst_drift, std::abs(physics.ObstacleKineticEnergy() / e0 - 1.0));
      }
    }
    std::printf("%s: energy drift %.3g, deepest overlap %.3g, escape %.3g over 2000 ticks\n", name,
                worst_drift, worst_depth, worst_escape);
    // Open arenas keep 0.1 % (physics_world_test.cc). With static cells the
    // drift measured 0.09 % (den312d), 0.23 % (room) and 0.43 % (random):
    // Box2D's vertex contacts at convex cell corners are not exactly elastic.
    // See docs/MODEL.md; this bound guards against the 5-96 % losses that
    // seams and exact-fit gaps caused.
    EXPECT_LT(worst_drift, 5e-3) << name;
    EXPECT_LT(worst_depth, 1e-3) << name;
    EXPECT_LT(worst_escape, 1e-3) << name;
  }
}

TEST(MapWorldTest, StartGoalAndEverySpawnLieInFreeSpace) {
  for (const char* name : kMapWorlds) {
    const WorldDef world = LoadMapWorld(name);
    EXPECT_FALSE(world.arena.IsBlocked(world.robot.start)) << name;
    EXPECT_FALSE(world.arena.IsBlocked(world.robot.goal)) << name;
    for (int run = 0; run < 50; ++run) {
      for (const ObstacleSpec& o : PlaceObstacles(world, run)) {
        EXPECT_LE(DepthIntoStatic(world.arena, o.position.x(), o.position.y(), o.radius), 0.0) << name << " run " << run;
        EXPECT_LE(Escape(world.arena, o.position.x(), o.position.y(), o.radius), 0.0) << name << " run " << run;
      }
    }
  }
}

// The acceptance test: in dynav's own trace, no obstacle overlaps a
// static cell by more than 1e-3 or leaves the arena, and the robot's disk
// never overlaps a static cell.
TEST(MapWorldTest, TraceShowsNoBodyInsideStaticCells) {
  for (const char* name : kMapWorlds) {
    const WorldDef world = LoadMapWorld(name);
    const auto out = testing::FreshTempDir(std::string("map-trace-") + name);
    const auto r = testing::RunDynav(std::string("run worlds/") + name + ".yaml --runs 3 --trace --quiet --out '" +
                                     out.string() + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    const testing::Trace trace = testing::ParseTrace(testing::ReadFile(out / name / "trace.csv"));
    ASSERT_EQ(trace.size(), 3u * world.planners.size()) << name;
    double obstacle_depth = -INFINITY, obstacle_escape = -INFINITY, robot_depth = -INFINITY;
    size_t samples = 0;
    for (const auto& [key, ticks] : trace) {
      for (const auto& [tick, substeps] : ticks) {
        for (const auto& [s, bodies] : substeps) {
          const testing::TraceBody& robot = bodies[0];
          robot_depth = std::max(robot_depth, DepthIntoStatic(world.arena, robot.x, robot.y, robot.radius));
          for (size_t o = 1; o < bodies.size(); ++o) {
            const testing::TraceBody& b = bodies[o];
            obstacle_depth = std::max(obstacle_depth, DepthIntoStatic(world.arena, b.x, b.y, b.radius));
            obstacle_escape = std::max(obstacle_escape, Escape(world.arena, b.x, b.y, b.radius));
            ++samples;
          }
        }
      }
    }
    std::printf("%s: %zu obstacle samples, deepest overlap %.3g, escape %.3g; robot %.3g\n", name,
                samples, obstacle_depth, obstacle_escape, robot_depth);
    EXPECT_GT(samples, 1000u) << name;
    EXPECT_LT(obstacle_depth, 1e-3) << name;
    EXPECT_LT(obstacle_escape, 1e-3) << name;
    EXPECT_LE(robot_depth, 0.0) << name;
  }
}

}  // namespace
}  // namespace dynav
