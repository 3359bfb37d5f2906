// The planner interface (SPEC section 3): one call per tick from what the
// robot senses to a velocity command. New planners implement Planner and
// register a type name (planner_registry.h).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "dynav/cost_layer.h"
#include "dynav/geometry.h"
#include "dynav/obstacle_future.h"
#include "dynav/overlay.h"
#include "dynav/planning_grid.h"
#include "dynav/robot_state.h"
#include "dynav/search_status.h"
#include "dynav/sensed_obstacle.h"
#include "dynav/planner_registry.h"
#include "dynav/world_def.h"

namespace dynav {

// What a planner may report about how it chose, beyond the command, in
// terms no layer around it needs to understand: the frame code draws the
// overlays, SimulateRun sums the counters into the run's record (each a
// runs.csv column), Python hands both out (docs/EMBEDDING.md, "Overlays and
// counters").
struct SearchDiagnostics {
  SearchStatus status = SearchStatus::kNoPath;
  int expanded = 0;  // nodes taken off the open list
};
// This tick's increment of one of the counters the planner's registration
// declares (PlannerRegistration::counters).
struct CounterIncrement {
  const char* name = "";  // a declared counter's name
  long long by = 1;
};
struct PlanDiagnostics {
  std::optional<SearchDiagnostics> search;  // planners that search the grid
  std::vector<Overlay> overlays;            // every overlay of the planner, each tick
  std::vector<CounterIncrement> counters;   // the counters this tick adds to
};

struct PlanOutput {
  MoveCommand command;
  std::vector<Cell> path;  // the cells the planner means to cross, robot cell first; may be empty
  PlanDiagnostics diagnostics;
};

// The run's true obstacle motion: the very course the run's obstacles
// follow, simulated once per run and shared (docs/MODEL.md, "Pairing"). Only
// the oracle reads it.
class ObstacleTruth {
 public:
  virtual ~ObstacleTruth() = default;
  // The obstacles' centres from the current tick's start on (boundaries the
  // run has left behind may be gone), covering at least `ticks` ticks of the
  // run. The reference stays valid for the run; its contents grow.
  virtual const ObstacleFuture& Cover(int ticks) = 0;
};

class Model;  // dynav/model.h

// What a planner may know of its run before the first tick.
struct RunContext {
  const WorldDef* world = nullptr;  // the run's world; outlives the run
  int run_index = 0;
  ObstacleTruth* truth = nullptr;   // only the oracle may use it
  // The world compiled (dynav/model.h), shared by every run of it; may be
  // null (a caller's own loop), and then a planner computes what it needs.
  const Model* model = nullptr;
};

class Planner {
 public:
  virtual ~Planner() = default;

  // Called once before the first Plan of a run (SimulateRun does); planners
  // that need the world's geometry or the run's future take it here.
  virtual void StartRun(const RunContext& /*context*/) {}

  // grid holds the static cells and the margins of the sensed obstacles
  // (marked with the planner's SensingDef). cost is scratch the caller owns,
  // one per run and the grid's size: a planner that shapes costs (B) resets
  // and writes it; any other planner may ignore it. It stays an argument, not part of a context
  // struct, so that planners written against the first interface compile.
  virtual PlanOutput Plan(const PlanningGrid& grid, const RobotState& robot,
                          const std::vector<SensedObstacle>& obstacles, Cell goal,
                          CostLayer* cost) = 0;
};

// The planner of def.type from its registration (planner_registry.h):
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
