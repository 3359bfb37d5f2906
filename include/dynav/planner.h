// The planner interface (SPEC section 3): one call per tick from what the
// robot senses to a velocity command. New planners implement Planner and
// register a type name (planner_registry.h).
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "dynav/astar.h"
#include "dynav/cost_layer.h"
#include "dynav/geometry.h"
#include "dynav/planning_grid.h"
#include "dynav/world_def.h"

namespace dynav {

// An obstacle as the robot senses it at the start of a tick.
struct SensedObstacle {
  int id = 0;                    // obstacle index in the world
  Vec2 position = Vec2::Zero();  // centre
  Vec2 velocity = Vec2::Zero();  // units per tick
  double radius = 0.0;
};

struct RobotState {
  Cell cell;          // the robot sits at this cell's centre
  int max_speed = 1;  // v_max, cells per tick along each axis
  double radius = 0.5;
};

// An integer velocity (paper eqs. 1-2): the robot moves from its cell to
// cell + (vx, vy) in one tick. (0, 0) waits.
struct MoveCommand {
  int vx = 0;
  int vy = 0;
};

// Where a planner expects an obstacle to be: its centre now, then at the
// end of each tick ahead.
struct PredictedObstacle {
  int id = 0;  // obstacle index in the world
  std::vector<Vec2> centres;
};

struct PlanOutput {
  MoveCommand command;
  std::vector<Cell> path;        // the A* path of this tick, robot cell first
  SearchStatus status = SearchStatus::kNoPath;
  int expanded = 0;              // A* nodes expanded
  bool repulsion_active = false; // B: some obstacle was on a collision course
  std::vector<int> collision_course_ids;  // B: those obstacles' ids
  // C: each sensed obstacle's predicted centres at the coming tick
  // boundaries (drawn in the frames).
  std::vector<PredictedObstacle> predicted;
};

// What a planner may know of its run before the first tick.
struct RunContext {
  const WorldDef* world = nullptr;  // the model; outlives the run
  int run_index = 0;                // only the oracle may use it (its true future)
};

class Planner {
 public:
  virtual ~Planner() = default;

  // Called once before the first Plan of a run (SimulateRun does); planners
  // that need the world's geometry or the run's future take it here.
  virtual void StartRun(const RunContext& /*context*/) {}

  // grid holds the static cells and the margins of the sensed obstacles;
  // cost is this planner's own layer, which it may reshape each tick (it is
  // reset by the planner, and read afterwards to draw the shaded cells).
  virtual PlanOutput Plan(const PlanningGrid& grid, const RobotState& robot,
                          const std::vector<SensedObstacle>& obstacles, Cell goal,
                          CostLayer* cost) = 0;
};

// Builds the planner of a PlannerDef (CreatePlanner, or a caller's own).
using PlannerFactory = std::function<std::unique_ptr<Planner>(const PlannerDef&)>;

// The planner of def.TypeName() from its registration (planner_registry.h):
// "astar" is the paper's algorithm A, "astar-apf" its algorithm B. Throws
// std::invalid_argument for a type nobody registered.
std::unique_ptr<Planner> CreatePlanner(const PlannerDef& def);

// The move along path to its farthest cell that the robot can reach this
// tick: the longest prefix of path inside the Chebyshev ball of radius
// max_speed around path[0], shortened while the straight segment to it
// crosses a blocked cell or the disk of robot_radius swept along it overlaps
// a static cell or the border. (0, 0) when path has fewer than two cells.
MoveCommand FarthestReachableMove(const PlanningGrid& grid, const std::vector<Cell>& path,
                                  int max_speed, double robot_radius = 0.0);

// Whether the robot may move straight from from's centre to to's: the cells
// it crosses are free, it cuts no corner of a blocked cell, and its disk of
// robot_radius swept along the move keeps clear of static cells and the
// border (the test FarthestReachableMove applies to every shortcut).
bool StraightMoveIsFree(const PlanningGrid& grid, Cell from, Cell to, double robot_radius);

}  // namespace dynav
