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

  double EffectiveGoalTolerance() const {
    return goal_tolerance < 0.0 ? static_cast<double>(max_speed) : goal_tolerance;
  }
};

// One explicitly placed obstacle.
struct ObstacleSpec {
  Vec2 position = Vec2::Zero();  // centre, arena units
  Vec2 velocity = Vec2::Zero();  // units per tick
  double radius = 1.5;
};

enum class SpeedMode { kFixed, kUniform };

struct ObstaclesDef {
  int count = 5;                 // random obstacles (ignored when list is given)
  double radius = 1.5;           // r_o
  double max_speed = 1.0;        // units per tick
  SpeedMode speed = SpeedMode::kFixed;
  double spawn_clearance = 3.0;  // keep-out disk around start and goal centres
  bool has_list = false;         // true: use list instead of random placement
  std::vector<ObstacleSpec> list;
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
