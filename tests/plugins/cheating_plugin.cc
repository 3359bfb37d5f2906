// A plugin whose planner commands five cells a tick whatever the robot's
// max_speed: the simulator must end its runs as `invalid`.
#include "dynav/planner.h"
#include "dynav/plugin.h"

namespace {

class FiveCellsPlanner : public dynav::Planner {
 public:
  explicit FiveCellsPlanner(const dynav::PlannerDef&) {}
  dynav::PlanOutput Plan(const dynav::PlanningGrid&, const dynav::RobotState&,
                         const std::vector<dynav::SensedObstacle>&, dynav::Cell, dynav::CostLayer*) override {
    dynav::PlanOutput out;
    out.command = {5, 0};
    return out;
  }
};

void RegisterTypes(dynav::PluginTypes* types) {
  types->push_back(dynav::RegistrationOf<dynav::NoParams, FiveCellsPlanner>("five-cells"));
}

}  // namespace

DYNAV_PLUGIN(RegisterTypes)
