// Where planner B's time goes in the Table I world: its ticks with the
// repulsion layer against those without, and the weighted searches alone.
//
//   build/bench/repulsion_bench --benchmark_counters_tabular=true
//
// BM_TickKinds reports `layer_us` and `plain_us`, the mean cost of a tick
// with and without an active cost layer, timed between a RunObserver's calls
// (tick end to tick end) over runs 0-19, and `layer_share`, the fraction of
// ticks with one. BM_LayerSearch replays the layer ticks' searches (grid,
// cost layer, start, goal recorded once) and reports `per_query` and
// `expanded`, the nodes taken off the open list per query. Argument 0 is the
// calibrated Table I world, 1 Table I with issue 2's first parameter values
// (bench/worlds/table1-first-values.yaml).
#include <benchmark/benchmark.h>

#include <chrono>
#include <utility>
#include <vector>

#include "dynav/astar.h"
#include "plan/apf_planner.h"
#include "dynav/cost_layer.h"
#include "dynav/planning_grid.h"
#include "dynav/simulation.h"
#include "table_one_worlds.h"

namespace dynav {
namespace {

constexpr int kRuns = 20;

const WorldDef& World(int which) { return which == 0 ? TableOneWorld() : FirstValuesWorld(); }
const PlannerDef& PlannerB(const WorldDef& world) { return world.planners[1]; }

using Clock = std::chrono::steady_clock;

// Adds each tick's duration to the layer or the plain total.
class TickTimer : public RunObserver {
 public:
  void OnTick(const TickView& view) override {
    const Clock::time_point now = Clock::now();
    if (running_) {
      const double us = std::chrono::duration<double, std::micro>(now - last_).count();
      Totals& t = view.cost->empty() ? plain : layer;
      t.us += us;
      ++t.ticks;
    }
    running_ = true;
    last_ = Clock::now();
  }
  // The first tick of a run has no start mark, so it is not counted.
  void OnRunEnd(const RunRecord& /*record*/) override { running_ = false; }

  struct Totals {
    double us = 0.0;
    long ticks = 0;
  };
  Totals layer;
  Totals plain;

 private:
  bool running_ = false;
  Clock::time_point last_;
};

void BM_TickKinds(benchmark::State& state) {
  const WorldDef& world = World(static_cast<int>(state.range(0)));
  TickTimer timer;
  for (auto _ : state) {
    for (int run = 0; run < kRuns; ++run) SimulateRun(world, PlannerB(world), run, &timer);
  }
  const double ticks = static_cast<double>(timer.layer.ticks + timer.plain.ticks);
  state.counters["layer_us"] = timer.layer.ticks > 0 ? timer.layer.us / timer.layer.ticks : 0.0;
  state.counters["plain_us"] = timer.plain.ticks > 0 ? timer.plain.us / timer.plain.ticks : 0.0;
  state.counters["layer_share"] = ticks > 0 ? timer.layer.ticks / ticks : 0.0;
}
BENCHMARK(BM_TickKinds)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

struct LayerQuery {
  PlanningGrid grid;
  CostLayer cost;
  Cell start;
};

// Copies the grid and cost layer of every tick with an active layer.
class LayerRecorder : public RunObserver {
 public:
  void OnTick(const TickView& view) override {
    if (!view.cost->empty()) queries.push_back(LayerQuery{*view.grid, *view.cost, view.robot_cell});
  }
  std::vector<LayerQuery> queries;
};

// Recorded once per world: the benchmark function runs several times.
const std::vector<LayerQuery>& LayerQueries(int which) {
  static std::vector<LayerQuery> queries[2];
  static bool recorded[2] = {false, false};
  if (!recorded[which]) {
    LayerRecorder recorder;
    for (int run = 0; run < kRuns; ++run) SimulateRun(World(which), PlannerB(World(which)), run, &recorder);
    queries[which] = std::move(recorder.queries);
    recorded[which] = true;
  }
  return queries[which];
}

void BM_LayerSearch(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  const WorldDef& world = World(which);
  const std::vector<LayerQuery>& queries = LayerQueries(which);
  const Cell goal = world.robot.goal;
  SearchOptions options;
  options.heuristic = PlannerB(world).Params<ApfParams>().heuristic;
  options.partial_when_unreachable = true;  // as the planners search
  AstarSearch search;
  double expanded = 0.0;
  for (auto _ : state) {
    for (const LayerQuery& q : queries) {
      const PathResult result = search.Find(q.grid, q.start, goal, options, &q.cost);
      expanded += result.expanded;
      benchmark::DoNotOptimize(result.cost);
    }
  }
  const double count = static_cast<double>(state.iterations()) * queries.size();
  state.counters["queries"] = static_cast<double>(queries.size());
  state.counters["expanded"] = expanded / count;
  state.counters["per_query"] = benchmark::Counter(count, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_LayerSearch)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dynav

BENCHMARK_MAIN();
