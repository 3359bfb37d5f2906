// Kinetic energy over the range of worlds the loader accepts (docs/MODEL.md,
// "Speed" and "Energy"): no obstacle can reach Box2D's clamp of 2 units per
// step; in open arenas at the edges of every key Box2D alone keeps the total
// within 0.1 % over 2000 ticks (the projection hardly acts); where Box2D does
// not (a disk struck while it touches a wall: fast crowded arenas, the map
// worlds) the projection keeps it within 0.01 % over max_ticks; and a run
// beyond 0.1 % fails the guard.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "dynav/batch.h"
#include "dynav/input_error.h"
#include "dynav/simulation.h"
#include "dynav/world_loader.h"
#include "physics/physics_world.h"
#include "sim/energy_guard.h"

namespace dynav {
namespace {

struct Case {
  int count;
  double radius;
  double speed;
  int substeps;
  int ticks = 2000;
  int runs = 4;
  std::string speed_mode = "fixed";
};

std::string WorldText(const Case& c) {
  char text[400];
  std::snprintf(text, sizeof text,
                "name: energy\narena: {width: 100, height: 100}\nrobot: {start: [0, 0], goal: [1, 0]}\n"
                "obstacles: {count: %d, radius: %.17g, max_speed: %.17g, speed: %s, spawn_clearance: 0}\n"
                "physics: {substeps: %d}\n",
                c.count, c.radius, c.speed, c.speed_mode.c_str(), c.substeps);
  return text;
}

struct Drift {
  double worst = 0.0;          // largest relative energy change of any run
  int runs_over_0_1 = 0;       // runs that changed it by more than 0.1 %
  double fastest = 0.0;        // fastest obstacle seen, units per tick
  double most_corrected = 0.0; // largest PhysicsWorld::EnergyCorrected of a run
  int runs_corrected = 0;      // runs in which the projection acted
  double deepest = 0.0;        // deepest overlap of an obstacle with a static cell
};

// Overlap of a disk with the blocked cells and the border (0 when clear).
double StaticOverlap(const ArenaDef& arena, const Vec2& p, double r) {
  double deepest = 0.0;
  const auto blocked = [&](int x, int y) {
    return x < 0 || y < 0 || x >= arena.width || y >= arena.height || arena.IsBlocked(Cell{x, y});
  };
  for (int x = int(std::floor(p.x() - r)) - 1; x <= int(std::floor(p.x() + r)) + 1; ++x)
    for (int y = int(std::floor(p.y() - r)) - 1; y <= int(std::floor(p.y() + r)) + 1; ++y) {
      if (!blocked(x, y)) continue;
      const Vec2 q(std::clamp(p.x(), double(x), double(x + 1)), std::clamp(p.y(), double(y), double(y + 1)));
      deepest = std::max(deepest, r - (p - q).norm());
    }
  return deepest;
}

// Steps each run's obstacles alone (the robot is a sensor and changes
// nothing) and measures the energy after every tick.
Drift Measure(const WorldDef& world, int runs, int ticks,
              double projection = kEnergyProjectionTolerance) {
  const int substeps = world.physics.substeps;
  Drift d;
  std::vector<ObstacleState> states;
  for (int run = 0; run < runs; ++run) {
    PhysicsWorld physics(world, PlaceObstacles(world, run), projection);
    const double e0 = physics.ObstacleKineticEnergy();
    double worst = 0.0;
    for (int tick = 0; tick < ticks; ++tick) {
      for (int s = 0; s < substeps; ++s) physics.Step(1.0 / substeps);
      worst = std::max(worst, std::abs(physics.ObstacleKineticEnergy() / e0 - 1.0));
      physics.GetObstacles(&states);
      for (const ObstacleState& o : states) {
        d.fastest = std::max(d.fastest, o.velocity.norm());
        if (!world.arena.blocked.empty())
          d.deepest = std::max(d.deepest, StaticOverlap(world.arena, o.position, o.radius));
      }
    }
    d.worst = std::max(d.worst, worst);
    d.runs_over_0_1 += worst > 1e-3;
    d.most_corrected = std::max(d.most_corrected, physics.EnergyCorrected());
    d.runs_corrected += physics.EnergyCorrected() > 0.0;
  }
  return d;
}

Drift Measure(const Case& c) {
  return Measure(LoadWorldFromString(WorldText(c), "energy.yaml"), c.runs, c.ticks);
}

// The issue's worlds: 12 disks of radius 3 at 4 substeps. sqrt(12) v can
// exceed the clamp of 8 per tick, so the loader refuses them and names the
// substeps that would do: ceil(1.05 sqrt(12) v / 2).
TEST(EnergyTest, TheIssuesWorldsAreRefusedWithTheSubstepsThatWouldDo) {
  for (const auto& [speed, needed] : {std::pair{5.0, 10}, std::pair{6.0, 11}, std::pair{7.5, 14}}) {
    try {
      LoadWorldFromString(WorldText(Case{12, 3.0, speed, 4}), "energy.yaml");
      ADD_FAILURE() << "accepted max_speed " << speed;
    } catch (const InputError& e) {
      EXPECT_NE(e.message().find("raise physics.substeps to " + std::to_string(needed) + " or more"),
                std::string::npos) << e.what();
      EXPECT_NO_THROW(LoadWorldFromString(WorldText(Case{12, 3.0, speed, needed}), "energy.yaml"));
      EXPECT_THROW(LoadWorldFromString(WorldText(Case{12, 3.0, speed, needed - 1}), "energy.yaml"), InputError);
    }
  }
}

// At the edges of what the loader accepts, in open arenas.
TEST(EnergyTest, EdgesOfSubstepsRadiiCountsAndSpeedsKeepTheirEnergy) {
  const Case cases[] = {
      {3, 1.5, 1.0, 1},                // one substep: sqrt(3) x 1.05 = 1.82 <= 2
      {1, 1.5, 7.6, 4},                // the fastest single obstacle at 4 substeps: 7.6 x 1.05 <= 8
      {12, 3.0, 2.19, 4},              // the issue's disks at their largest speed, 8 / 1.05 / sqrt 12
      {10, 1.5, 2.0, 64, 300, 2},      // most substeps
      {12, 0.05, 1.0, 4},              // tiny disks
      {2, 20.0, 1.0, 4},               // large disks
      {40, 1.5, 1.0, 4},               // crowded
      {12, 3.0, 0.01, 4, 500, 2},      // slow: the restitution threshold is 0
      {12, 3.0, 2.19, 4, 2000, 4, "uniform"},
  };
  for (const Case& c : cases) {
    const Drift d = Measure(c);
    EXPECT_LT(d.worst, 1e-3) << WorldText(c);
    // Box2D's own error: the projection restored less than 0.1 % in all.
    EXPECT_LT(d.most_corrected, 1e-3) << WorldText(c);
    EXPECT_LT(d.fastest, 2.0 * c.substeps) << WorldText(c);
  }
}

// The issue's worlds at the substeps the loader asks for: no obstacle comes
// near the clamp, but Box2D's sequential contact solver does not keep the
// energy of a disk struck while it slides along a wall (measured: a single
// such contact gave +20 %). The projection keeps every run within 0.01 %.
TEST(EnergyTest, FastCrowdedWorldsNeverReachTheClampAndKeepTheirEnergy) {
  for (const auto& [speed, substeps] : {std::pair{5.0, 10}, std::pair{7.5, 14}}) {
    const Case c{12, 3.0, speed, substeps, 2000, 8};
    const Drift d = Measure(c);
    std::printf("max_speed %g, %d substeps: worst %.3g %%, %d of %d runs corrected, most %.3g %%, fastest %.2f\n",
                speed, substeps, 100 * d.worst, d.runs_corrected, c.runs, 100 * d.most_corrected, d.fastest);
    EXPECT_LT(d.fastest, 2.0 * substeps / 1.05);
    EXPECT_LE(d.worst, 1.01 * kEnergyProjectionTolerance);
  }
}

// The shipped map worlds over their max_ticks, obstacles alone (a run of a
// robot that cannot pass the doors lasts this long). Box2D alone drifts by
// several percent in some runs (den312d: up to 15 % in 20 runs); with the
// projection every run stays within 0.01 %, no obstacle enters a static cell
// and none comes near the clamp.
TEST(EnergyTest, MapWorldsKeepTheirEnergyOverMaxTicks) {
  for (const char* name : {"maps-den312d", "maps-room-64-64-8", "maps-random-64-64-10"}) {
    const WorldDef world = LoadWorld(std::string(DYNAV_SOURCE_DIR) + "/worlds/" + name + ".yaml");
    const Drift d = Measure(world, 20, world.max_ticks);
    std::printf("%s: worst %.3g %%, %d of 20 runs corrected, most %.3g %%, fastest %.2f, deepest %.3g\n", name,
                100 * d.worst, d.runs_corrected, 100 * d.most_corrected, d.fastest, d.deepest);
    EXPECT_LE(d.worst, 1.01 * kEnergyProjectionTolerance) << name;
    EXPECT_EQ(d.deepest, 0.0) << name;
    EXPECT_LT(d.fastest, 2.0 * world.physics.substeps / 1.05) << name;
  }
  // What the projection is for: Box2D alone on den312d.
  const WorldDef den = LoadWorld(std::string(DYNAV_SOURCE_DIR) + "/worlds/maps-den312d.yaml");
  const Drift raw = Measure(den, 20, den.max_ticks, std::numeric_limits<double>::infinity());
  EXPECT_GT(raw.worst, 0.01);
  EXPECT_EQ(raw.most_corrected, 0.0);
}

// The smallest case of Box2D's error: disk A leaves the left wall at 0.5
// while disk B, touching it, comes in at 1. Each contact's bounce is set
// from its closing speed at the start of the step, and the wall's is 0, so
// the wall stops A dead and B bounces off A and the wall as off one
// immovable body: the energy grows by 71 %. The projection scales A and B
// only; C, far away, keeps its velocity to the bit.
TEST(EnergyTest, TheProjectionRestoresTheEnergyOfAStruckDiskOnAWall) {
  const WorldDef world = LoadWorldFromString(
      "name: squeeze\narena: {width: 20, height: 10}\nrobot: {start: [19, 9], goal: [18, 9]}\n"
      "obstacles: {list: []}\n", "squeeze.yaml");
  const std::vector<ObstacleSpec> disks = {{Vec2(1.005, 5), Vec2(0.5, 0), 1.0},
                                           {Vec2(2.995, 5), Vec2(-1, 0), 1.0},
                                           {Vec2(15, 5), Vec2(0.3, 0.2), 1.0}};
  std::vector<ObstacleState> states;
  double raw_ratio = 0.0;
  for (const bool project : {false, true}) {
    PhysicsWorld physics(world, disks, project ? kEnergyProjectionTolerance : std::numeric_limits<double>::infinity());
    const double e0 = physics.ObstacleKineticEnergy();
    physics.Step(0.25);
    physics.GetObstacles(&states);
    const double ratio = physics.ObstacleKineticEnergy() / e0;
    if (!project) {
      raw_ratio = ratio;
      EXPECT_GT(ratio, 1.5);  // measured 1.708: A at 0, B at 1.492
      EXPECT_NEAR(states[0].velocity.x(), 0.0, 1e-6);
    } else {
      EXPECT_NEAR(ratio, 1.0, 1e-6);
      EXPECT_NEAR(physics.EnergyCorrected(), raw_ratio - 1.0, 1e-6);  // the same Box2D step, restored
      EXPECT_GT(states[1].velocity.x(), 1.0f);  // B still bounces back, slower
    }
    EXPECT_EQ(states[2].velocity.x(), 0.3f);
    EXPECT_EQ(states[2].velocity.y(), 0.2f);
  }
}

TEST(EnergyTest, TheGuardFailsARunBeyondATenthOfAPercent) {
  const auto where = [] { return std::string("world w, planner A, run 4, tick 1559"); };
  EXPECT_NO_THROW(CheckObstacleEnergy(100.0, 100.099, where));
  EXPECT_NO_THROW(CheckObstacleEnergy(100.0, 99.901, where));
  EXPECT_NO_THROW(CheckObstacleEnergy(0.0, 0.0, where));  // no moving obstacles
  try {
    CheckObstacleEnergy(100.0, 120.5, where);
    ADD_FAILURE();
  } catch (const EnergyGuardFailure& e) {
    EXPECT_NE(std::string(e.what()).find("run 4, tick 1559: the obstacles' kinetic energy changed by +20.5 %"),
              std::string::npos) << e.what();
  }
  EXPECT_THROW(CheckObstacleEnergy(100.0, 99.89, where), EnergyGuardFailure);
  EXPECT_THROW(CheckObstacleEnergy(100.0, std::nan(""), where), EnergyGuardFailure);
}

}  // namespace
}  // namespace dynav
