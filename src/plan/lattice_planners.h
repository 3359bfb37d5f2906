// Planners C and O for continuous robots (robot.model holonomic or
// unicycle): the same roles as src/plan/predictive_planner.h and
// oracle_planner.h, searching the state lattice of the model's motion
// primitives (plan/state_lattice.h) instead of integer moves. The grid
// planners create these in StartRun when the world's robot is continuous.
#pragma once

#include <memory>

#include "dynav/planner.h"
#include "plan/state_lattice.h"

namespace dynav {

// C: every tick, the sensed obstacles predicted over `horizon` ticks
// (PredictObstacles), a best-first search to the horizon or the goal with
// `margin`, and without it when the margin leaves no way through; plays the
// plan's first primitive from the robot's exact state. The two searches of
// a tick expand at most tick_expansions states together.
class LatticePredictivePlanner : public Planner {
 public:
  LatticePredictivePlanner(const WorldDef& world, int horizon, double margin, int tick_expansions);
  PlanOutput Plan(const PlanningGrid& grid, const RobotState& robot,
                  const std::vector<SensedObstacle>& obstacles, Cell goal,
                  CostLayer* cost) override;

 private:
  WorldDef world_;
  int horizon_;
  double margin_;
  int tick_expansions_;
  StateLattice lattice_;
};

// O: one A* over the run's true obstacle course to max_ticks within a budget
// of expansions; follows the plan while the robot is where the plan put it,
// searches again otherwise or when the plan ends short of the goal. When the
// budget runs out, a weighted A* to the goal, and while that finds no plan,
// C's search over the true course every tick and the weighted A* again every
// few ticks.
class LatticeOraclePlanner : public Planner {
 public:
  explicit LatticeOraclePlanner(const RunContext& context);
  PlanOutput Plan(const PlanningGrid& grid, const RobotState& robot,
                  const std::vector<SensedObstacle>& obstacles, Cell goal,
                  CostLayer* cost) override;

 private:
  const WorldDef* world_;
  ObstacleTruth* truth_;
  StateLattice lattice_;
  LatticePlan plan_;
  int plan_start_ = -1;  // the tick at which plan_ begins
  bool receding_ = false;  // the exact search ran out of budget: any plan to the goal, else C's search
  int next_try_ = 0;       // receding: the tick of the next weighted search to the goal
  int tick_ = 0;
};

// C's search of one tick, within a budget of expansions: best-first to the
// horizon or the goal with margin, and again without it when the margin
// leaves no way through (the search ran out of states, not of budget). A
// search that runs out of budget gives its deepest plan, ending where the
// static cost-to-go is least (StateLattice::Search).
struct RecedingQuery {
  LatticePose pose;
  int start_tick = 0;  // the future's tick at which the robot is at pose
  int horizon = 1;     // ticks
  double margin = 0.0;
  int search_expansions = 1;  // at most this many in each search
  int tick_expansions = 1;    // and this many in both together
};
// Adds the expansions to *expanded.
LatticePlan RecedingSearch(StateLattice* lattice, const ObstacleFuture& future, const FutureExtender& extend,
                           const RecedingQuery& query, int* expanded);

// The cells a plan's poses pass, the first pose's first, without repeats.
std::vector<Cell> LatticePlanCells(const LatticePlan& plan, int from);

}  // namespace dynav
