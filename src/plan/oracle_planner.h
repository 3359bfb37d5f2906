// Oracle O (`type: oracle`): the space-time search of planner C run once over
// the run's true obstacle course (RunContext::truth, the very motion the run
// then shows) to max_ticks, with no sensing limit and no margin. Exact for
// the robot's move set: when O crashes or times out, no sequence of moves
// reaches the goal in that run without contact (docs/MODEL.md, "Planners C
// and O").
#pragma once

#include <memory>

#include "dynav/planner.h"
#include "dynav/planner_registry.h"
#include "plan/space_time_search.h"

namespace dynav {

class OraclePlanner : public Planner {
 public:
  explicit OraclePlanner(const PlannerDef&) {}
  void StartRun(const RunContext& context) override;
  PlanOutput Plan(const PlanningGrid& grid, const RobotState& robot,
                  const std::vector<SensedObstacle>& obstacles, Cell goal,
                  CostLayer* cost) override;

 private:
  void SearchFrom(Cell cell);

  const WorldDef* world_ = nullptr;
  std::unique_ptr<SpaceTimeSearch> search_;
  ObstacleTruth* truth_ = nullptr;  // the run's own obstacle course
  std::unique_ptr<Planner> continuous_;  // a holonomic or unicycle robot's (lattice_planners.h)
  SpaceTimePath path_;
  int path_start_ = 0;  // the tick at which path_ begins
  int tick_ = 0;
};

}  // namespace dynav
