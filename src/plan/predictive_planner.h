// Planner C (`type: predictive`): predicts the sensed obstacles' motion over
// a horizon and plans in space-time against it, waits included, every tick
// (docs/MODEL.md, "Planners C and O").
#pragma once

#include <memory>

#include "dynav/planner.h"
#include "dynav/planner_registry.h"
#include "plan/space_time_search.h"

namespace dynav {

// type: predictive's keys.
struct PredictiveParams final : PlannerParamsOf<PredictiveParams> {
  int horizon = 20;     // ticks searched ahead
  double margin = 0.5;  // added to r_o + r_r around each predicted obstacle
  // Continuous robots: lattice states expanded a tick, both searches
  // together (each at most 1500); fewer bound the worst tick, and crash
  // more (docs/CALIBRATION.md, "Planner C on continuous robots").
  int expansions = 3000;
  void Visit(ParamVisitor& v) override;
};

class PredictivePlanner : public Planner {
 public:
  explicit PredictivePlanner(const PlannerDef& def);
  void StartRun(const RunContext& context) override;
  PlanOutput Plan(const PlanningGrid& grid, const RobotState& robot,
                  const std::vector<SensedObstacle>& obstacles, Cell goal,
                  CostLayer* cost) override;

 private:
  int horizon_;
  double margin_;
  int expansions_;  // PredictiveParams::expansions
  WorldDef world_;  // the geometry C may know: arena, robot, substeps
  std::unique_ptr<SpaceTimeSearch> search_;
  std::unique_ptr<Planner> continuous_;  // a holonomic or unicycle robot's (lattice_planners.h)
};

}  // namespace dynav
