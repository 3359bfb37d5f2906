// The definition of a world: what a world file says, read once, then read-only.
//
// Every field has the default a world file gets when it leaves the key out;
// units are arena units (1 = one grid cell) and ticks (1 = one planning
// iteration). docs/WORLD_FORMAT.md describes the YAML keys one by one.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dynav/geometry.h"
#include "dynav/kinematics.h"
#include "dynav/planner_params.h"

namespace dynav {

struct ArenaDef {
  int width = 100;   // cells
  int height = 100;  // cells
  // MovingAI map that supplies static cells; empty for an open arena.
  // Stored as given in the world file and resolved against its folder.
  std::string map_path;
  std::string map_resolved_path;
  // Static (blocked) cells, row-major with y up: blocked[y * width + x].
  // Empty when there is no map.
  std::vector<std::uint8_t> blocked;

  bool IsBlocked(Cell c) const {
    return !blocked.empty() && blocked[static_cast<size_t>(c.y) * width + c.x] != 0;
  }
  bool Contains(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < width && c.y < height; }
  // Whether the disk overlaps a blocked cell (touching is not overlapping);
  // if so and cell is given, stores the first such cell found.
  bool DiskOverlapsBlocked(const Vec2& centre, double radius, Cell* cell = nullptr) const;
};

// The robot's obstacle sensor (docs/MODEL.md, "Sensing"), shared by every
// planner of the world; a planner's sensing_radius overrides radius.
enum class SensorType { kDisk, kFov, kLidar };

struct SensorDef {
  SensorType type = SensorType::kDisk;
  double radius = 15.0;          // range: an obstacle's disk must come closer than this (kLidar: `range`)
  double fov = 360.0;            // kFov, kLidar: the cone's full angle, degrees in (0, 360]
  int beams = 360;               // kLidar: rays spread evenly over fov
  double noise_position = 0.0;   // standard deviation of each sensed coordinate, units
  double noise_velocity = 0.0;   // standard deviation of each velocity component, units per tick
  double dropout = 0.0;          // chance in [0, 1] that a seen obstacle is missed this tick
  int latency = 0;               // ticks between seeing and the planner's input
};

struct RobotDef {
  Cell start{1, 1};
  Cell goal{98, 98};
  int max_speed = 1;       // v_max: cells per tick along each axis
  double radius = 0.5;     // r_r
  // Reached when the distance to the goal cell centre is below this.
  // A negative value means "v_max" (the paper's convention).
  double goal_tolerance = -1.0;
  SensorDef sensor;
  // robot.model and its limits; a continuous robot's max_speed key is
  // kinematics.max_speed, and max_speed above is its ceiling (the planners'
  // local map, cells per tick).
  KinematicsDef kinematics;

  double EffectiveGoalTolerance() const {
    if (goal_tolerance >= 0.0) return goal_tolerance;
    return kinematics.continuous() ? kinematics.max_speed : static_cast<double>(max_speed);
  }
};

// One explicitly placed obstacle.
struct ObstacleSpec {
  Vec2 position = Vec2::Zero();  // centre, arena units
  Vec2 velocity = Vec2::Zero();  // units per tick
  double radius = 1.5;
};

enum class SpeedMode { kFixed, kUniform };

// How obstacles move (docs/MODEL.md, "Crowds"): ballistic disks (the paper's),
// or agents that steer toward goals by ORCA or the social force model.
enum class ObstacleBehaviour { kBallistic, kOrca, kSocialForce };
// Where the agents start and go: on a circle with antipodal goals, across a
// square (CrowdNav's two scenarios), or as listed in CrowdDef::agents.
enum class CrowdScenario { kCircleCrossing, kSquareCrossing, kAgents };
// circle-crossing: evenly spaced (the ORCA paper's circle, turned by a random
// angle per run) or at random angles (CrowdNav's).
enum class CrowdPlacement { kEven, kRandom };
// What an agent does within arrival_distance of its goal: stand still (it
// keeps avoiding others), or head back to where it started.
enum class ArrivalRule { kStop, kNewGoal };

// One listed agent.
struct AgentSpec {
  Vec2 start = Vec2::Zero();  // centre, arena units
  Vec2 goal = Vec2::Zero();
  double radius = 1.5;
};

// ORCA's parameters for crowd agents, as the paper names them; the defaults
// are those of its 250-agent circle, one time unit a tick.
struct CrowdOrcaDef {
  double neighbor_dist = 15.0;      // units
  int max_neighbors = 10;
  double time_horizon = 10.0;       // ticks
  double time_horizon_obst = 10.0;  // ticks
};

// Helbing and Molnar's parameters for crowd agents (v0 is the crowd's
// preferred_speed); units and ticks.
struct CrowdSocialForceDef {
  double tau = 0.5;
  double V0 = 2.1;
  double sigma = 0.3;
  double delta_t = 2.0;
  double U0 = 10.0;
  double R = 0.2;
  double phi = 100.0;  // degrees
  double c = 0.5;
};

// The agents' goals and steering; read only when the behaviour is not
// ballistic. The agents' radius is ObstaclesDef::radius (or each listed
// agent's), their speed limit ObstaclesDef::max_speed.
struct CrowdDef {
  CrowdScenario scenario = CrowdScenario::kCircleCrossing;
  CrowdPlacement placement = CrowdPlacement::kEven;
  double radius = 4.0;         // the circle's radius, or half the square's side
  bool has_centre = false;     // false: the arena's centre
  Vec2 centre = Vec2::Zero();
  double preferred_speed = 1.0;     // units per tick toward the goal
  double arrival_distance = -1.0;   // arrived closer than this; negative: the agent's radius
  ArrivalRule on_arrival = ArrivalRule::kStop;
  bool sees_robot = false;     // true: agents avoid the robot too
  // The robot's discomfort: a tick in which its disk comes closer than this
  // to an agent's counts in runs.csv's discomfort_ticks (CrowdNav's 0.2).
  double personal_distance = 0.2;
  std::vector<AgentSpec> agents;    // kAgents
  CrowdOrcaDef orca;
  CrowdSocialForceDef social_force;
};

struct ObstaclesDef {
  int count = 5;                 // random obstacles (ignored when list is given)
  double radius = 1.5;           // r_o
  double max_speed = 1.0;        // units per tick
  SpeedMode speed = SpeedMode::kFixed;
  double spawn_clearance = 3.0;  // keep-out disk around start and goal centres
  bool has_list = false;         // true: use list instead of random placement
  std::vector<ObstacleSpec> list;
  ObstacleBehaviour behaviour = ObstacleBehaviour::kBallistic;
  CrowdDef crowd;                // behaviour orca or social-force only

  bool IsCrowd() const { return behaviour != ObstacleBehaviour::kBallistic; }
  // The number of obstacles (or agents) every run has.
  int AgentCount() const {
    if (IsCrowd() && crowd.scenario == CrowdScenario::kAgents) return static_cast<int>(crowd.agents.size());
    return has_list ? static_cast<int>(list.size()) : count;
  }
};

struct PhysicsDef {
  int substeps = 4;  // Box2D steps per tick
};

// What the Sense step of a run uses (Simulation::Sense): which obstacles the
// robot sees and how wide it marks them in the planning grid. A world file
// gives both as keys of the planner (safety_margin, sensing_radius); the
// loader gives a planner without sensing_radius robot.sensor.radius, so this
// is the range the planner's sensor uses (every other sensor key is
// robot.sensor's).
struct SensingDef {
  double safety_margin = 0.5;    // added to r_o + r_r when marking cells
  double sensing_radius = 15.0;  // obstacles farther than this are not seen
};

// One planner of the world: its name, its registered type
// (planner_registry.h), what it senses, and its type's own parameters
// (planner_params.h; each type's struct sits in its planner's file).
struct PlannerDef {
  std::string name;              // key in the world file, e.g. "A"
  std::string type = "astar";    // the world file's `type:` word
  SensingDef sensing;            // the Sense step's parameters
  AnyPlannerParams params;       // the type's keys; empty means its defaults

  // The parameters as the type's struct T (T's defaults while empty).
  template <typename T>
  const T& Params() const { return params.As<T>(); }
  template <typename T>
  T& MutableParams() { return params.Mutable<T>(); }
};

// The paper's published numbers for one planner in one table.
struct ReferenceRow {
  std::string planner;
  double iterations = 0.0;
  double distance = 0.0;
  double failure_rate = 0.0;
  int runs = 20;  // the paper ran 20 simulations per table
};

struct ReferenceDef {
  std::string table;  // "I".."IV"; empty when the world has no reference
  std::vector<ReferenceRow> rows;
};

struct WorldDef {
  std::string name = "world";  // output folder name
  std::string source_path;     // the world file it was read from
  std::uint64_t seed = 1;
  int runs = 20;
  int max_ticks = 2000;
  ArenaDef arena;
  RobotDef robot;
  ObstaclesDef obstacles;
  PhysicsDef physics;
  // Plugins the world loads before its planners (dynav/plugin.h), resolved
  // against the world file's folder.
  std::vector<std::string> plugins;
  std::vector<PlannerDef> planners;  // in file order
  ReferenceDef reference;
};

}  // namespace dynav
