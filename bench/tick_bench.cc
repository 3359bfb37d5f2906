// What one tick costs: the whole pipeline (sense, rasterize, plan, act,
// collide) against bare Box2D stepping of the same obstacles.
//
//   build/bench/tick_bench --benchmark_counters_tabular=true
//
// Each benchmark reports `per_tick`, seconds per simulated tick. The
// *FirstValues benchmarks do the same on Table I as issue 2 first defined it
// (bench/worlds/table1-first-values.yaml: smaller obstacles, B's influence
// disk of radius 8 instead of the calibrated 16), which separates what the
// simulator costs from what the calibrated planner B computes.
#include <benchmark/benchmark.h>

#include "dynav/planner.h"
#include "dynav/simulation.h"
#include "physics/physics_world.h"
#include "table_one_worlds.h"

namespace dynav {
namespace {

// Bare Box2D: the same obstacles, `substeps` steps per tick, nothing else.
void BareBox2dTick(benchmark::State& state, const WorldDef& world) {
  PhysicsWorld physics(world, PlaceObstacles(world, 0));
  const int substeps = world.physics.substeps;
  for (auto _ : state) {
    for (int s = 0; s < substeps; ++s) physics.Step(1.0 / substeps);
  }
  state.counters["per_tick"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate |
                                                                       benchmark::Counter::kInvert);
}
void BM_BareBox2dTick(benchmark::State& state) { BareBox2dTick(state, TableOneWorld()); }
void BM_BareBox2dTickFirstValues(benchmark::State& state) { BareBox2dTick(state, FirstValuesWorld()); }
BENCHMARK(BM_BareBox2dTick);
BENCHMARK(BM_BareBox2dTickFirstValues);

// Whole runs of the world (runs 0-19 in turn) with planner range(0), timed
// per tick.
void FullTick(benchmark::State& state, const WorldDef& world) {
  const PlannerDef& planner = world.planners[static_cast<size_t>(state.range(0))];
  double ticks = 0;
  int run = 0;
  for (auto _ : state) {
    const RunRecord record = SimulateRun(world, planner, run);
    run = (run + 1) % 20;
    ticks += record.ticks;
  }
  state.SetLabel(planner.name);
  state.counters["per_tick"] =
      benchmark::Counter(ticks, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
// The same runs stepped by hand through the Simulation API, as an embedding
// application drives them (docs/EMBEDDING.md).
void StepTick(benchmark::State& state, const WorldDef& world) {
  const PlannerDef& def = world.planners[static_cast<size_t>(state.range(0))];
  double ticks = 0;
  int run = 0;
  for (auto _ : state) {
    Simulation sim(world, def, run);
    std::unique_ptr<Planner> planner = CreatePlanner(def);
    CostLayer cost(sim.grid().size());
    while (!sim.done())
      sim.Step(planner->Plan(sim.grid(), sim.robot(), sim.sensed(), sim.goal(), &cost).command);
    run = (run + 1) % 20;
    ticks += sim.tick();
  }
  state.SetLabel(def.name);
  state.counters["per_tick"] =
      benchmark::Counter(ticks, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
void BM_StepTick(benchmark::State& state) { StepTick(state, TableOneWorld()); }
BENCHMARK(BM_StepTick)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// bench/python_tick.py's trivial policies in C++: one diagonal step toward
// the goal every tick, or the same step unless the grid blocks its cell (then
// wait).
class TowardGoal : public Planner {
 public:
  explicit TowardGoal(bool reads_grid) : reads_grid_(reads_grid) {}
  PlanOutput Plan(const PlanningGrid& grid, const RobotState& robot, const std::vector<SensedObstacle>&,
                  Cell goal, CostLayer*) override {
    PlanOutput out;
    const Cell c = robot.cell;
    out.command = {(goal.x > c.x) - (goal.x < c.x), (goal.y > c.y) - (goal.y < c.y)};
    if (reads_grid_ && grid.IsBlocked(Cell{c.x + out.command.vx, c.y + out.command.vy})) out.command = {};
    return out;
  }

 private:
  bool reads_grid_;
};

// Table I's runs 0-19 stepped through the Simulation API with TowardGoal
// (range(0): whether it reads the grid), as python_tick.py steps them from
// Python: the C++ side of that comparison, which python_tick.py runs.
void BM_TowardGoalTick(benchmark::State& state) {
  const WorldDef& world = TableOneWorld();
  double ticks = 0;
  int run = 0;
  TowardGoal policy(state.range(0) != 0);
  for (auto _ : state) {
    Simulation sim(world, world.planners[0], run);
    while (!sim.done()) sim.Step(policy.Plan(sim.grid(), sim.robot(), sim.sensed(), sim.goal(), nullptr).command);
    run = (run + 1) % 20;
    ticks += sim.tick();
  }
  state.counters["per_tick"] =
      benchmark::Counter(ticks, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_TowardGoalTick)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_FullTick(benchmark::State& state) { FullTick(state, TableOneWorld()); }
void BM_FullTickFirstValues(benchmark::State& state) { FullTick(state, FirstValuesWorld()); }
BENCHMARK(BM_FullTick)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FullTickFirstValues)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dynav

BENCHMARK_MAIN();
