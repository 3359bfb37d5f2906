#include "plan/astar_planner.h"

#include "plan/path_tracker.h"

namespace dynav {

// The words of the heuristic key, for A and B alike.
void VisitHeuristic(ParamVisitor& v, Heuristic* heuristic) {
  v.Choice("heuristic", heuristic, {"euclidean", "octile"});
}

void AstarParams::Visit(ParamVisitor& v) { VisitHeuristic(v, &heuristic); }

PlanOutput AstarPlanner::Plan(const PlanningGrid& grid, const RobotState& robot,
                              const std::vector<SensedObstacle>& /*obstacles*/, Cell goal,
                              CostLayer* cost) {
  cost->Reset();
  PlanOutput out = SearchAndMove(grid, robot, goal, nullptr);
  // A continuous robot tracks the path instead of jumping along it.
  if (robot.kinematics.continuous()) out.command = TrackPath(grid, robot, out.path);
  return out;
}

PlanOutput AstarPlanner::SearchAndMove(const PlanningGrid& grid, const RobotState& robot,
                                       Cell goal, const CostLayer* cost) {
  SearchOptions options;
  options.heuristic = heuristic_;
  options.partial_when_unreachable = true;
  PathResult found = search_.Find(grid, robot.cell, goal, options,
                                  cost != nullptr && !cost->empty() ? cost : nullptr);
  PlanOutput out;
  out.diagnostics.search = SearchDiagnostics{found.status, found.expanded};
  out.path = std::move(found.cells);
  out.command = FarthestReachableMove(grid, out.path, robot.max_speed, robot.radius);
  return out;
}

namespace {
const PlannerRegistrar kAstarRegistrar(RegistrationOf<AstarParams, AstarPlanner>("astar"));
}  // namespace

}  // namespace dynav
