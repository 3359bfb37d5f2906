// What one tick costs: the whole pipeline (sense, rasterize, plan, act,
// collide) against bare Box2D stepping of the same obstacles.
//
//   build/bench/tick_bench --benchmark_counters_tabular=true
//
// Each benchmark reports `per_tick`, seconds per simulated tick.
#include <benchmark/benchmark.h>

#include "dynav/simulation.h"
#include "dynav/world_loader.h"
#include "physics/physics_world.h"

namespace dynav {
namespace {

const WorldDef& TableOneWorld() {
  static const WorldDef world = LoadWorld(DYNAV_SOURCE_DIR "/worlds/paper/table1-sparse.yaml");
  return world;
}

// Bare Box2D: the same obstacles, `substeps` steps per tick, nothing else.
void BM_BareBox2dTick(benchmark::State& state) {
  const WorldDef& world = TableOneWorld();
  PhysicsWorld physics(world, PlaceObstacles(world, 0));
  const int substeps = world.physics.substeps;
  for (auto _ : state) {
    for (int s = 0; s < substeps; ++s) physics.Step(1.0 / substeps);
  }
  state.counters["per_tick"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate |
                                                                       benchmark::Counter::kInvert);
}
BENCHMARK(BM_BareBox2dTick);

// Whole runs of the Table I world (runs 0-19 in turn), timed per tick.
void BM_FullTick(benchmark::State& state) {
  const WorldDef& world = TableOneWorld();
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
BENCHMARK(BM_FullTick)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dynav

BENCHMARK_MAIN();
