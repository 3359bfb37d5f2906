// A planner of one's own as a plugin, `type: greedy`: each tick it takes the
// free move that ends nearest the goal, or waits. It reads one key,
// `patience`, the ticks it waits at the start.
//
//   dynav run --plugin build-greedy/greedy.so examples/greedy_planner/greedy.yaml
// runs it beside the paper's A and B (docs/EMBEDDING.md, "Plugins").
#include "dynav/planner.h"
#include "dynav/plugin.h"

namespace {

// Its keys, described once: the loader reads them, ValidateWorld checks them
// and world.yaml writes them from this.
struct GreedyParams final : dynav::PlannerParamsOf<GreedyParams> {
  double patience = 0;  // ticks
  void Visit(dynav::ParamVisitor& v) override { v.Number("patience", &patience, 0, 1000); }
};

class GreedyPlanner : public dynav::Planner {
 public:
  explicit GreedyPlanner(const dynav::PlannerDef& def)
      : wait_(static_cast<int>(def.Params<GreedyParams>().patience)) {}

  dynav::PlanOutput Plan(const dynav::PlanningGrid& grid, const dynav::RobotState& robot,
                         const std::vector<dynav::SensedObstacle>&, dynav::Cell goal,
                         dynav::CostLayer*) override {
    dynav::PlanOutput out;
    if (wait_-- > 0) return out;
    double best = (dynav::CellCentre(robot.cell) - dynav::CellCentre(goal)).norm();
    for (int vx = -robot.max_speed; vx <= robot.max_speed; ++vx)
      for (int vy = -robot.max_speed; vy <= robot.max_speed; ++vy) {
        const dynav::Cell to{robot.cell.x + vx, robot.cell.y + vy};
        if (!grid.Contains(to) || !dynav::StraightMoveIsFree(grid, robot.cell, to, robot.radius)) continue;
        const double d = (dynav::CellCentre(to) - dynav::CellCentre(goal)).norm();
        if (d < best) best = d, out.command = {vx, vy};
      }
    return out;
  }

 private:
  int wait_;
};

void RegisterTypes(dynav::PluginTypes* types) {
  types->push_back(dynav::RegistrationOf<GreedyParams, GreedyPlanner>("greedy"));
}

}  // namespace

DYNAV_PLUGIN(RegisterTypes)
