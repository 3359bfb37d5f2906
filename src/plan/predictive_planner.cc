#include "plan/predictive_planner.h"

#include <cmath>

#include "plan/lattice_planners.h"
#include "plan/obstacle_prediction.h"

namespace dynav {

PredictivePlanner::PredictivePlanner(const PlannerDef& def)
    : horizon_(def.Params<PredictiveParams>().horizon),
      margin_(def.Params<PredictiveParams>().margin),
      expansions_(def.Params<PredictiveParams>().expansions) {}

void PredictiveParams::Visit(ParamVisitor& v) {
  v.Integer("horizon", &horizon, 1, 1000);
  v.Number("margin", &margin, 0, 100);
  v.Integer("expansions", &expansions, 1, 100000000);
}

void PredictivePlanner::StartRun(const RunContext& context) {
  // Only the world's geometry, never the run index: C knows what it senses.
  world_ = *context.world;
  world_.planners.clear();
  continuous_.reset();
  if (world_.robot.kinematics.continuous()) {
    continuous_ = std::make_unique<LatticePredictivePlanner>(world_, horizon_, margin_, expansions_);
    return;
  }
  search_ = SpaceTimeSearch::ForRun(context);
  search_->CostToGo();  // before the first tick is timed (a copy of the model's has it)
}

PlanOutput PredictivePlanner::Plan(const PlanningGrid& grid, const RobotState& robot,
                                   const std::vector<SensedObstacle>& obstacles, Cell goal, CostLayer* cost) {
  if (continuous_) return continuous_->Plan(grid, robot, obstacles, goal, cost);
  if (!search_) {
    // Called without StartRun (a caller's own loop): the grid's static
    // cells, the robot and the goal are all C needs, with default substeps.
    world_.arena.width = grid.width();
    world_.arena.height = grid.height();
    world_.arena.blocked.assign(static_cast<size_t>(grid.size()), 0);
    bool any = false;
    for (int i = 0; i < grid.size(); ++i)
      if (grid.At(i) == CellState::kStatic) world_.arena.blocked[i] = 1, any = true;
    if (!any) world_.arena.blocked.clear();
    world_.robot.max_speed = robot.max_speed;
    world_.robot.radius = robot.radius;
    world_.robot.goal = goal;
    if (robot.kinematics.continuous()) {
      world_.robot.kinematics = robot.kinematics;
      continuous_ = std::make_unique<LatticePredictivePlanner>(world_, horizon_, margin_, expansions_);
      return continuous_->Plan(grid, robot, obstacles, goal, cost);
    }
    search_ = std::make_unique<SpaceTimeSearch>(world_);
  }
  const ObstacleFuture future = PredictObstacles(obstacles, world_.arena, world_.physics.substeps, horizon_);
  SpaceTimeQuery query;
  query.start = robot.cell;
  query.horizon = horizon_;
  query.margin = margin_;
  query.terminal_cost = &search_->CostToGo();
  SpaceTimePath path = search_->Search(future, query);
  if (!path.reached && path.ticks < horizon_ && margin_ > 0.0) {
    // Boxed in with the margin: without it there may still be a way out.
    query.margin = 0.0;
    SpaceTimePath bare = search_->Search(future, query);
    if (bare.reached || bare.ticks > path.ticks) path = std::move(bare);
  }
  PlanOutput out;
  if (path.ticks > 0) out.command = path.moves[0];
  out.path = path.cells;
  out.diagnostics.search = SearchDiagnostics{path.reached ? SearchStatus::kFound : SearchStatus::kPartial,
                                             path.cells_swept};
  // Where it expects each sensed obstacle over the horizon, and its disk at the end.
  out.diagnostics.overlays.push_back(PredictedPathsOverlay(future, obstacles, horizon_));
  return out;
}

namespace {
const PlannerRegistrar kPredictiveRegistrar(RegistrationOf<PredictiveParams, PredictivePlanner>("predictive"));
}  // namespace

}  // namespace dynav
