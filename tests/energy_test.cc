// Kinetic energy over the range of worlds the loader accepts (docs/MODEL.md,
// "Speed"): no obstacle can reach Box2D's clamp of 2 units per step, the
// total stays within 0.1 % over 2000 ticks at the edges of every key, and a
// run that changes it by more than 1 % stops with an error.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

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
  double worst = 0.0;       // largest relative energy change of any run
  int runs_over_0_1 = 0;    // runs that changed it by more than 0.1 %
  int runs_over_guard = 0;  // ... by more than the guard's 1 %
  double fastest = 0.0;     // fastest obstacle seen, units per tick
};

// Steps each run's obstacles alone (the robot is a sensor and changes
// nothing) and measures the energy after every tick.
Drift Measure(const Case& c) {
  const WorldDef world = LoadWorldFromString(WorldText(c), "energy.yaml");
  Drift d;
  std::vector<ObstacleState> states;
  for (int run = 0; run < c.runs; ++run) {
    PhysicsWorld physics(world, PlaceObstacles(world, run));
    const double e0 = physics.ObstacleKineticEnergy();
    double worst = 0.0;
    for (int tick = 0; tick < c.ticks; ++tick) {
      for (int s = 0; s < c.substeps; ++s) physics.Step(1.0 / c.substeps);
      worst = std::max(worst, std::abs(physics.ObstacleKineticEnergy() / e0 - 1.0));
      physics.GetObstacles(&states);
      for (const ObstacleState& o : states) d.fastest = std::max(d.fastest, o.velocity.norm());
      if (worst > kEnergyTolerance) break;  // SimulateRun would have stopped here
    }
    d.worst = std::max(d.worst, worst);
    d.runs_over_0_1 += worst > 1e-3;
    d.runs_over_guard += worst > kEnergyTolerance;
  }
  return d;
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
    EXPECT_LT(d.fastest, 2.0 * c.substeps) << WorldText(c);
  }
}

// The issue's worlds at the substeps the loader asks for: no obstacle comes
// near the clamp, but Box2D's sequential contact solver does not keep the
// energy of a disk struck while it slides along a wall (measured: a single
// such contact gave +20 %). Those runs exceed the guard and SimulateRun
// stops them; most runs stay within 0.1 % (docs/MODEL.md, "Speed").
TEST(EnergyTest, FastCrowdedWorldsNeverReachTheClampAndTheGuardCatchesSqueezes) {
  for (const auto& [speed, substeps] : {std::pair{5.0, 10}, std::pair{7.5, 14}}) {
    const Case c{12, 3.0, speed, substeps, 2000, 8};
    const Drift d = Measure(c);
    std::printf("max_speed %g, %d substeps: worst %.3g %%, %d of %d runs over 0.1 %%, %d over 1 %%, fastest %.2f\n",
                speed, substeps, 100 * d.worst, d.runs_over_0_1, c.runs, d.runs_over_guard, d.fastest);
    EXPECT_LT(d.fastest, 2.0 * substeps / 1.05);
    EXPECT_LE(d.runs_over_0_1, c.runs / 4);
  }
}

TEST(EnergyTest, TheGuardStopsARunBeyondOnePercent) {
  const auto where = [] { return std::string("world w, planner A, run 4, tick 1559"); };
  EXPECT_NO_THROW(CheckObstacleEnergy(100.0, 100.99, where));
  EXPECT_NO_THROW(CheckObstacleEnergy(100.0, 99.01, where));
  EXPECT_NO_THROW(CheckObstacleEnergy(0.0, 0.0, where));  // no moving obstacles
  try {
    CheckObstacleEnergy(100.0, 120.5, where);
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("run 4, tick 1559: the obstacles' kinetic energy changed by +20.5 %"),
              std::string::npos) << e.what();
  }
  EXPECT_THROW(CheckObstacleEnergy(100.0, 98.9, where), std::runtime_error);
}

}  // namespace
}  // namespace dynav
