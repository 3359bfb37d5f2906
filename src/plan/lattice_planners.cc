#include "plan/lattice_planners.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "plan/obstacle_prediction.h"

namespace dynav {
namespace {

// C: a best-first search with f = depth + 1.3 h (weight 1 took up to twice
// as long for paths a few ticks shorter; 2 made them 10 % longer; 6 runs
// each, docs/MODEL.md), at most 1500 expansions a search and the world's
// `expansions` (PredictiveParams, default 3000) for a tick's two searches
// together: counted rather than timed so that runs stay reproducible.
constexpr double kPredictiveWeight = 1.3;
constexpr int kPredictiveSearchExpansions = 1500;
// O: A* (weight 1, the earliest arrival) while it needs at most 20000
// expansions. Else a weighted A* to the goal over the true course: any plan
// it finds reaches the goal when played, earliest or not. While that finds
// none, C's search over the true course every tick, with C's shipped
// horizon and margin, and the weighted A* again every few ticks (nearer the
// goal it needs fewer states).
constexpr int kOracleExactExpansions = 20000;
constexpr double kOracleGreedyWeight = 2.0;
constexpr int kOracleGreedyExpansions = 20000;
constexpr int kOracleRetryExpansions = 10000;
constexpr int kOracleRetryTicks = 10;
constexpr int kOracleRecedingHorizon = 20;
constexpr double kOracleRecedingMargin = 0.5;
// When C's search ends short of its horizon, the robot may be heading into a
// dead end it cannot see: a deepest-first search without the margin over a
// longer horizon looks for a way to stay free that long.
constexpr int kOracleEscapeHorizon = 40;
constexpr int kOracleEscapeExpansions = 5000;

// Whether the robot is where a plan's pose put it (the same doubles when it
// played the plan; anything else means a caller moved it).
bool SamePose(const LatticePose& a, const LatticePose& b) {
  const double e = 1e-9;
  return (a.position - b.position).norm() < e && std::abs(a.heading - b.heading) < e &&
         (a.velocity - b.velocity).norm() < e && std::abs(a.speed - b.speed) < e &&
         std::abs(a.omega - b.omega) < e;
}

}  // namespace

std::vector<Cell> LatticePlanCells(const LatticePlan& plan, int from) {
  std::vector<Cell> cells;
  for (size_t k = static_cast<size_t>(from); k < plan.poses.size(); ++k) {
    const Cell c = CellAt(plan.poses[k].position);
    if (cells.empty() || !(cells.back() == c)) cells.push_back(c);
  }
  return cells;
}

LatticePlan RecedingSearch(StateLattice* lattice, const ObstacleFuture& future, const FutureExtender& extend,
                           const RecedingQuery& receding, int* expanded) {
  LatticeQuery query;
  query.start = receding.pose;
  query.start_tick = receding.start_tick;
  query.horizon = receding.horizon;
  query.exact = false;
  query.weight = kPredictiveWeight;
  int left = receding.tick_expansions;
  const auto search = [&](double margin) {
    query.margin = margin;
    query.max_expansions = std::min(receding.search_expansions, left);
    LatticePlan plan = lattice->Search(future, query, extend);
    *expanded += plan.expanded;
    left -= plan.expanded;
    return plan;
  };
  LatticePlan plan = search(receding.margin);
  if (plan.complete && !plan.reached && plan.ticks < receding.horizon && receding.margin > 0.0 && left > 0) {
    // Boxed in with the margin: without it there may still be a way out.
    LatticePlan bare = search(0.0);
    if (bare.reached || bare.ticks > plan.ticks) plan = std::move(bare);
  }
  return plan;
}

LatticePredictivePlanner::LatticePredictivePlanner(const WorldDef& world, int horizon, double margin,
                                                   int tick_expansions)
    : world_(world),
      horizon_(horizon),
      margin_(margin),
      tick_expansions_(tick_expansions),
      lattice_(world, LatticeOptions{}) {}

PlanOutput LatticePredictivePlanner::Plan(const PlanningGrid&, const RobotState& robot,
                                          const std::vector<SensedObstacle>& obstacles, Cell, CostLayer*) {
  const ObstacleFuture future = PredictObstacles(obstacles, world_.arena, world_.physics.substeps, horizon_);
  int expanded = 0;
  const LatticePose pose = StateLattice::PoseOf(robot);
  RecedingQuery query;
  query.pose = pose;
  query.horizon = horizon_;
  query.margin = margin_;
  query.search_expansions = std::min(kPredictiveSearchExpansions, tick_expansions_);
  query.tick_expansions = tick_expansions_;
  const LatticePlan plan = RecedingSearch(&lattice_, future, {}, query, &expanded);
  PlanOutput out;
  out.command = plan.ticks > 0 ? plan.commands[0] : lattice_.BrakeCommand(pose);
  out.path = LatticePlanCells(plan, 0);
  out.diagnostics.search =
      SearchDiagnostics{plan.reached ? SearchStatus::kFound : SearchStatus::kPartial, expanded};
  out.diagnostics.overlays.push_back(PredictedPathsOverlay(future, obstacles, horizon_));
  return out;
}

LatticeOraclePlanner::LatticeOraclePlanner(const RunContext& context)
    : world_(context.world), truth_(context.truth), lattice_(*context.world, LatticeOptions{}) {
  if (truth_ == nullptr)
    throw std::logic_error("the oracle needs its run's obstacle course (RunContext::truth; Simulation::run_context)");
}

PlanOutput LatticeOraclePlanner::Plan(const PlanningGrid&, const RobotState& robot,
                                      const std::vector<SensedObstacle>&, Cell, CostLayer*) {
  const LatticePose pose = StateLattice::PoseOf(robot);
  const int k = tick_ - plan_start_;
  int expanded = 0;
  const bool on_plan = plan_start_ >= 0 && k < plan_.ticks && SamePose(plan_.poses[k], pose);
  if (!on_plan || (receding_ && !plan_.reached)) {
    LatticeQuery query;
    query.start = pose;
    query.start_tick = tick_;
    query.horizon = world_->max_ticks - tick_;
    query.exact = true;
    query.max_expansions = kOracleExactExpansions;
    ObstacleTruth* truth = truth_;
    const FutureExtender extend = [truth](int ticks) { truth->Cover(ticks); };
    bool ran_out = false;  // the exact search ran out of budget just now
    if (!receding_) {
      plan_ = lattice_.Search(truth->Cover(tick_), query, extend);
      expanded = plan_.expanded;
      // Too many states within the earliest arrival's reach: from now on
      // any plan to the goal will do.
      receding_ = ran_out = !plan_.complete;
      next_try_ = tick_;
    }
    if (receding_ && tick_ >= next_try_) {
      query.weight = kOracleGreedyWeight;
      query.max_expansions = ran_out ? kOracleGreedyExpansions : kOracleRetryExpansions;
      plan_ = lattice_.Search(truth->Cover(tick_), query, extend);
      expanded += plan_.expanded;
      next_try_ = tick_ + kOracleRetryTicks;
    }
    if (receding_ && !plan_.reached) {
      RecedingQuery receding;
      receding.pose = pose;
      receding.start_tick = tick_;
      receding.horizon = std::min(kOracleRecedingHorizon, query.horizon);
      receding.margin = kOracleRecedingMargin;
      receding.search_expansions = kPredictiveSearchExpansions;  // C's search, as C's default plays it
      receding.tick_expansions = 2 * kPredictiveSearchExpansions;
      plan_ = RecedingSearch(&lattice_, truth->Cover(tick_), extend, receding, &expanded);
      if (!plan_.reached && plan_.ticks < receding.horizon) {
        LatticeQuery escape = query;
        escape.horizon = std::min(kOracleEscapeHorizon, query.horizon);
        escape.exact = false;
        escape.weight = kPredictiveWeight;
        escape.deepest_first = true;
        escape.max_expansions = kOracleEscapeExpansions;
        LatticePlan out = lattice_.Search(truth->Cover(tick_), escape, extend);
        expanded += out.expanded;
        if (out.reached || out.ticks > plan_.ticks) plan_ = std::move(out);
      }
    }
    plan_start_ = tick_;
  }
  const int at = tick_ - plan_start_;
  PlanOutput out;
  out.command = at < plan_.ticks ? plan_.commands[at] : lattice_.BrakeCommand(pose);
  out.path = LatticePlanCells(plan_, at);
  out.diagnostics.search =
      SearchDiagnostics{plan_.reached ? SearchStatus::kFound : SearchStatus::kPartial, expanded};
  ++tick_;
  return out;
}

}  // namespace dynav
