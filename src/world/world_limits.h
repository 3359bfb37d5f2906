// The bounds a world must keep, shared by the loader (which reports them at
// the key) and ValidateWorld (which names the field).
#pragma once

#include <cstddef>
#include <string>

#include "dynav/world_def.h"

namespace dynav {

constexpr int kMaxSide = 4096;             // cells per arena side
constexpr int kMaxRuns = 1'000'000;
constexpr int kMaxTicks = 1'000'000;
constexpr int kMaxSubsteps = 64;
constexpr int kMaxRobotSpeed = 10;         // cells per tick along each axis
constexpr int kMaxSensorLatency = 1000;    // ticks
constexpr int kMaxLidarBeams = 4096;       // a lidar's rays per tick
constexpr int kMaxObstacleCount = 100'000;
// A world's seed: the range of --seed (a signed 64-bit integer's).
constexpr long long kMaxSeed = 9'223'372'036'854'775'807;
constexpr size_t kMaxListedObstacles = 10'000;  // the overlap check is pairwise
// Box2D 2.4 clamps any body's motion to b2_maxTranslation = 2 units per step
// and keeps the clamped velocity, so a faster obstacle would silently slow
// down for good.
constexpr double kMaxUnitsPerStep = 2.0;
// The clamp must lie this far above the fastest reachable speed: Box2D's
// contact solver does not conserve energy exactly.
constexpr double kSpeedHeadroom = 1.05;

// Names become folder names and CSV fields: letters, digits, '.', '_' and
// '-', not empty, not starting with '.', at most kMaxNameLength characters.
constexpr size_t kMaxNameLength = 255;
// What is wrong with name, e.g. "is too long: 256 characters, at most 255",
// or "" when it is a safe name.
std::string NameProblem(const std::string& name);

// The fastest any obstacle can ever move, units per tick: the kinetic-energy
// bound (validate_world.cc explains it).
double ObstacleSpeedBound(const ObstaclesDef& obstacles);
// Why obstacles this fast would reach Box2D's clamp at physics.substeps
// (the bound with kSpeedHeadroom against kMaxUnitsPerStep), or "" when they
// do not: the one rule the loader and ValidateWorld share.
std::string SpeedProblem(const ObstaclesDef& obstacles, const PhysicsDef& physics);

}  // namespace dynav
