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
// Continuous robots (robot.model holonomic, unicycle): per tick, and per
// tick per tick for the changes. A unicycle turns at most half a turn per
// tick, so that no coordinate of its arc turns back twice within one
// (the static sweep, src/collision/swept_arc.cc, relies on it).
constexpr double kMaxRobotAccel = 20.0;
constexpr double kMaxRobotOmega = 3.141592653589793;
constexpr double kMaxRobotAlpha = 6.283185307179586;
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

constexpr int kMaxCrowdNeighbors = 1000;   // crowd.orca.max_neighbors
// Why crowd agents of this max_speed would reach Box2D's clamp, or "" when
// they do not: their speed is set every step, so the bound is max_speed
// itself (no energy argument), with kSpeedHeadroom for contacts.
std::string CrowdSpeedProblem(const ObstaclesDef& obstacles, const PhysicsDef& physics);

// Whether the crowd's agents fit where the world puts them, or "" when they
// do: the circle or square inside the arena, evenly spaced agents apart,
// listed agents' starts and goals inside the arena and off blocked cells,
// their starts apart from each other and from the robot's start. *agent is
// the listed agent at fault, or -1 (the scenario's radius and centre).
std::string CrowdLayoutProblem(const WorldDef& world, int* agent);
// The agents' arrival distance: crowd.arrival_distance, or their radius.
inline double ArrivalDistance(const CrowdDef& crowd, double agent_radius) {
  return crowd.arrival_distance < 0.0 ? agent_radius : crowd.arrival_distance;
}

// Why planner `name` of type oracle cannot run beside a crowd that sees the
// robot: the one message of the loader and ValidateWorld.
inline std::string OracleUnavailable(const std::string& name) {
  return "planner " + name + " has type oracle, which is not available when obstacles.crowd.sees_robot is true: "
         "the agents then avoid the robot, so their future depends on what the robot does and no plan can be "
         "made against it in advance (docs/MODEL.md, \"Crowds\")";
}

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
