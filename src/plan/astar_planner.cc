#include "plan/astar_planner.h"

namespace dynav {

AstarPlanner::AstarPlanner(const PlannerDef& def) : def_(def) {}

PlanOutput AstarPlanner::Plan(const PlanningGrid& grid, const RobotState& robot,
                              const std::vector<SensedObstacle>& /*obstacles*/, Cell goal,
                              CostLayer* cost) {
  cost->Reset();
  return SearchAndMove(grid, robot, goal, nullptr);
}

PlanOutput AstarPlanner::SearchAndMove(const PlanningGrid& grid, const RobotState& robot,
                                       Cell goal, const CostLayer* cost) {
  SearchOptions options;
  options.heuristic = def_.heuristic;
  options.partial_when_unreachable = true;
  PathResult found = search_.Find(grid, robot.cell, goal, options,
                                  cost != nullptr && !cost->empty() ? cost : nullptr);
  PlanOutput out;
  out.diagnostics.search = SearchDiagnostics{found.status, found.expanded};
  out.path = std::move(found.cells);
  out.command = FarthestReachableMove(grid, out.path, robot.max_speed, robot.radius);
  return out;
}

PlannerRegistration AstarRegistration() {
  PlannerRegistration r;
  r.type = "astar";
  r.read = [](const PlannerParams&, PlannerDef* def) { def->type = PlannerType::kAstar; };
  r.create = [](const PlannerDef& def) { return std::make_unique<AstarPlanner>(def); };
  return r;
}

}  // namespace dynav
