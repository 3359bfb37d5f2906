#include "plan/oracle_planner.h"

#include <stdexcept>

#include "plan/lattice_planners.h"

namespace dynav {

void OraclePlanner::StartRun(const RunContext& context) {
  if (context.truth == nullptr)
    throw std::logic_error("the oracle needs its run's obstacle course (RunContext::truth; Simulation::run_context)");
  world_ = context.world;
  continuous_.reset();
  if (world_->robot.kinematics.continuous()) {
    continuous_ = std::make_unique<LatticeOraclePlanner>(context);
    return;
  }
  search_ = SpaceTimeSearch::ForRun(context);
  truth_ = context.truth;
  path_ = SpaceTimePath{};
  path_start_ = -1;
  tick_ = 0;
}

void OraclePlanner::SearchFrom(Cell cell) {
  SpaceTimeQuery query;
  query.start = cell;
  query.start_tick = tick_;
  query.horizon = world_->max_ticks - tick_;
  query.terminal_cost = &search_->CostToGo();
  ObstacleTruth* truth = truth_;
  path_ = search_->Search(truth->Cover(tick_), query, [truth](int ticks) { truth->Cover(ticks); });
  path_start_ = tick_;
}

PlanOutput OraclePlanner::Plan(const PlanningGrid& grid, const RobotState& robot,
                               const std::vector<SensedObstacle>& obstacles, Cell goal, CostLayer* cost) {
  if (continuous_) return continuous_->Plan(grid, robot, obstacles, goal, cost);
  if (!search_) throw std::logic_error("the oracle needs its run (Planner::StartRun) before it plans");
  // One search for the whole run; again only if the robot is not where the
  // plan put it (a caller that did not follow it).
  const int k = tick_ - path_start_;
  if (path_start_ < 0 || k > path_.ticks || path_.cells[k] != robot.cell) SearchFrom(robot.cell);
  const int at = tick_ - path_start_;
  PlanOutput out;
  if (at < path_.ticks) out.command = path_.moves[at];
  out.path.assign(path_.cells.begin() + at, path_.cells.end());
  out.diagnostics.search = SearchDiagnostics{path_.reached ? SearchStatus::kFound : SearchStatus::kPartial,
                                             at == 0 ? path_.cells_swept : 0};
  ++tick_;
  return out;
}

namespace {
// type: oracle, which has no keys of its own.
const PlannerRegistrar kOracleRegistrar(RegistrationOf<NoParams, OraclePlanner>("oracle"));
}  // namespace

}  // namespace dynav
