// A planner of one's own, registered as `type: greedy`: each tick it takes
// the free move that ends nearest the goal, or waits. It reads one key,
// `patience`, the ticks it waits at the start.
//
//   greedy_planner WORLD.yaml [RUNS]
// runs the world's planners and greedy side by side and prints one line each.
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "dynav/batch.h"
#include "dynav/input_error.h"
#include "dynav/planner_registry.h"
#include "dynav/world_loader.h"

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

const dynav::PlannerRegistrar kGreedy(dynav::RegistrationOf<GreedyParams, GreedyPlanner>("greedy"));

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: greedy_planner WORLD.yaml [RUNS]\n");
    return 2;
  }
  try {
    dynav::WorldDef world = dynav::LoadWorld(argv[1]);
    dynav::PlannerDef greedy;
    greedy.name = "greedy";
    greedy.type = "greedy";
    world.planners.push_back(greedy);
    dynav::BatchOptions options;
    options.runs = argc > 2 ? std::atoi(argv[2]) : 20;
    const dynav::BatchResult result = dynav::RunBatch(world, options);
    for (const dynav::PlannerDef& p : world.planners) {
      int reached = 0, crashed = 0, n = 0;
      for (const dynav::RunRecord& r : result.records) {
        if (r.planner != p.name) continue;
        ++n;
        reached += r.outcome == dynav::Outcome::kReached;
        crashed += r.crashed;
      }
      std::printf("%s: %d runs, %d reached, %d crashed\n", p.name.c_str(), n, reached, crashed);
    }
  } catch (const dynav::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
