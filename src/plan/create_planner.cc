#include "dynav/planner.h"
#include "plan/apf_planner.h"
#include "plan/astar_planner.h"

namespace dynav {

std::unique_ptr<Planner> CreatePlanner(const PlannerDef& def) {
  switch (def.type) {
    case PlannerType::kAstar:
      return std::make_unique<AstarPlanner>(def);
    case PlannerType::kAstarApf:
      return std::make_unique<ApfPlanner>(def);
  }
  return nullptr;
}

}  // namespace dynav
