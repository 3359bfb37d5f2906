// Algorithm A of the paper: A* from the robot's cell to the goal every tick
// on the planning grid, then one move to the farthest reachable path cell.
#pragma once

#include "dynav/astar.h"
#include "dynav/planner.h"
#include "dynav/planner_registry.h"

namespace dynav {

// type: astar's keys.
struct AstarParams final : PlannerParamsOf<AstarParams> {
  Heuristic heuristic = Heuristic::kEuclidean;
  void Visit(ParamVisitor& v) override;
};

// Reads or writes the heuristic key (A's and B's).
void VisitHeuristic(ParamVisitor& v, Heuristic* heuristic);

class AstarPlanner : public Planner {
 public:
  explicit AstarPlanner(const PlannerDef& def) : AstarPlanner(def.Params<AstarParams>().heuristic) {}
  explicit AstarPlanner(Heuristic heuristic) : heuristic_(heuristic) {}
  PlanOutput Plan(const PlanningGrid& grid, const RobotState& robot,
                  const std::vector<SensedObstacle>& obstacles, Cell goal,
                  CostLayer* cost) override;

 protected:
  // Searches grid (with cost, when it holds factors) and turns the path into
  // a move. When the goal is unreachable the robot heads for the reachable
  // cell nearest the goal; when that is its own cell it waits.
  PlanOutput SearchAndMove(const PlanningGrid& grid, const RobotState& robot, Cell goal,
                           const CostLayer* cost);

  Heuristic heuristic() const { return heuristic_; }

 private:
  Heuristic heuristic_;
  AstarSearch search_;
};

}  // namespace dynav
