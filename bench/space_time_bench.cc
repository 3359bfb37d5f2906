// What planner C's tick and oracle O's whole-run search cost on Table IV's
// world (10 obstacles), the densest paper world.
//
//   build/bench/space_time_bench --benchmark_counters_tabular=true
//
// BM_PredictiveTick plays runs 0-99 of C three times through the Simulation
// API and times every Plan call: `mean_us` and `worst_us` (wall clock) and
// `cpu_*` (this thread's CPU time) over all ticks played, `least3_*` over
// each tick's least CPU time of its three plays. BM_OracleSearch times O's one search of a run (its true
// future simulated as far as the search reads it, and the sweep to the
// goal or max_ticks): `mean_ms` and `worst_ms` over the runs.
// BM_LatticePredictiveTick and BM_LatticeOracleRun do the same for C's tick
// and O's whole run (every Plan call) with the unicycle of
// worlds/kinematics/ in that world, runs 0-19.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <map>
#include <memory>
#include <string>

#include "dynav/planner.h"
#include "dynav/simulation.h"
#include "dynav/world_loader.h"
#include "plan/predictive_planner.h"

namespace dynav {
namespace {

const WorldDef& TableFourWorld() {
  static const WorldDef world = LoadWorld(DYNAV_SOURCE_DIR "/worlds/paper/table4-dense.yaml");
  return world;
}

const PlannerDef& PlannerOfType(const WorldDef& world, const std::string& type) {
  for (const PlannerDef& p : world.planners)
    if (p.type == type) return p;
  throw std::runtime_error("table4-dense.yaml lists no planner of type " + type);
}

double MicrosSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
}

// This thread's CPU time in microseconds: on a shared machine a wall-clock
// worst case mostly measures the scheduler, so both are reported.
double ThreadCpuMicros() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e6 + t.tv_nsec / 1e3;
}

// Wall-clock and CPU times of a number of calls or runs: totals and worsts.
struct Timings {
  double wall = 0.0, wall_worst = 0.0, cpu = 0.0, cpu_worst = 0.0;
  long count = 0;

  void Add(double wall_time, double cpu_time) {
    wall += wall_time, wall_worst = std::max(wall_worst, wall_time);
    cpu += cpu_time, cpu_worst = std::max(cpu_worst, cpu_time);
    ++count;
  }
  void Add(const Timings& t) {
    wall += t.wall, cpu += t.cpu, count += t.count;
    wall_worst = std::max(wall_worst, t.wall_worst), cpu_worst = std::max(cpu_worst, t.cpu_worst);
  }
  // mean_UNIT, worst_UNIT (wall clock), cpu_mean_UNIT, cpu_worst_UNIT.
  void Report(benchmark::State& state, const std::string& unit) const {
    state.counters["mean_" + unit] = wall / std::max(1L, count);
    state.counters["worst_" + unit] = wall_worst;
    state.counters["cpu_mean_" + unit] = cpu / std::max(1L, count);
    state.counters["cpu_worst_" + unit] = cpu_worst;
  }
};

// Plan calls in microseconds, over `runs` runs.
struct PlayTimes : Timings {
  void ReportTicks(benchmark::State& state, int runs) const {
    state.counters["runs"] = runs;
    state.counters["ticks"] = static_cast<double>(count);
    Report(state, "us");
  }
};

// Plays run `run` of def in world through the Simulation API, timing every
// Plan call (wall clock and this thread's CPU); on_tick(tick, cpu_us) sees
// each call's CPU time.
template <typename OnTick>
PlayTimes PlayRun(const WorldDef& world, const PlannerDef& def, int run, const OnTick& on_tick) {
  PlayTimes t;
  Simulation sim(world, def, run);
  std::unique_ptr<Planner> planner = CreatePlanner(def);
  planner->StartRun(sim.run_context());
  CostLayer cost(sim.grid().size());
  while (!sim.done()) {
    const double cpu_start = ThreadCpuMicros();
    const auto start = std::chrono::steady_clock::now();
    const PlanOutput plan = planner->Plan(sim.grid(), sim.robot(), sim.sensed(), sim.goal(), &cost);
    const double us = MicrosSince(start), cpu_us = ThreadCpuMicros() - cpu_start;
    t.Add(us, cpu_us);
    on_tick(sim.tick(), cpu_us);
    sim.Step(plan.command);
  }
  return t;
}

PlayTimes PlayRun(const WorldDef& world, const PlannerDef& def, int run) {
  return PlayRun(world, def, run, [](int, double) {});
}

// Whole runs (or searches) in milliseconds.
struct RunTimes : Timings {
  void Report(benchmark::State& state) const {
    state.counters["runs"] = static_cast<double>(count);
    Timings::Report(state, "ms");
  }
};

void BM_PredictiveTick(benchmark::State& state) {
  const WorldDef& world = TableFourWorld();
  const PlannerDef& def = PlannerOfType(world, "predictive");
  constexpr int kRuns = 100;
  PlayTimes all;
  int played = 0;
  // Each run is played three times; a tick's least CPU time of the three is
  // its cost with the scheduler's and the neighbours' share taken out.
  std::map<std::pair<int, int>, double> least_cpu;
  for (auto _ : state) {
    const int run = played++ % kRuns;
    all.Add(PlayRun(world, def, run, [&](int tick, double cpu_us) {
      auto [slot, fresh] = least_cpu.emplace(std::make_pair(run, tick), cpu_us);
      if (!fresh) slot->second = std::min(slot->second, cpu_us);
    }));
  }
  double least_total = 0.0, least_worst = 0.0;
  for (const auto& [key, us] : least_cpu) least_total += us, least_worst = std::max(least_worst, us);
  all.ReportTicks(state, played);
  state.counters["least3_mean_us"] = least_total / std::max<size_t>(1, least_cpu.size());
  state.counters["least3_worst_us"] = least_worst;
}
BENCHMARK(BM_PredictiveTick)->Unit(benchmark::kMillisecond)->Iterations(300);

void BM_OracleSearch(benchmark::State& state) {
  const WorldDef& world = TableFourWorld();
  const PlannerDef& def = PlannerOfType(world, "oracle");
  RunTimes times;
  for (auto _ : state) {
    Simulation sim(world, def, static_cast<int>(times.count));
    std::unique_ptr<Planner> planner = CreatePlanner(def);
    CostLayer cost(sim.grid().size());
    const double cpu_start = ThreadCpuMicros();
    const auto start = std::chrono::steady_clock::now();
    planner->StartRun(sim.run_context());
    benchmark::DoNotOptimize(planner->Plan(sim.grid(), sim.robot(), sim.sensed(), sim.goal(), &cost));
    times.Add(MicrosSince(start) / 1000.0, (ThreadCpuMicros() - cpu_start) / 1000.0);
  }
  times.Report(state);
}
BENCHMARK(BM_OracleSearch)->Unit(benchmark::kMillisecond)->Iterations(100);

// Table IV's world with the unicycle of worlds/kinematics/ (issue 23): C and
// O search the state lattice (src/plan/state_lattice.cc).
const WorldDef& TableFourUnicycle() {
  static const WorldDef world = [] {
    WorldDef w = TableFourWorld();
    KinematicsDef& k = w.robot.kinematics;
    k.model = RobotModel::kUnicycle;
    k.max_speed = 1.0, k.max_accel = 0.5, k.max_omega = 1.0, k.max_alpha = 0.5;
    return w;
  }();
  return world;
}

// C's `expansions` a tick is the argument: its default, 3000, and 400, a
// budget that bounds the worst tick (docs/PERFORMANCE.md).
void BM_LatticePredictiveTick(benchmark::State& state) {
  const WorldDef& world = TableFourUnicycle();
  PlannerDef def = PlannerOfType(world, "predictive");
  def.MutableParams<PredictiveParams>().expansions = static_cast<int>(state.range(0));
  PlayTimes all;
  int run = 0;
  for (auto _ : state) all.Add(PlayRun(world, def, run++));
  all.ReportTicks(state, run);
}
BENCHMARK(BM_LatticePredictiveTick)->Arg(3000)->Arg(400)->Unit(benchmark::kMillisecond)->Iterations(20);

// O's whole run: every Plan call of the run (its first search and, when
// that runs out of budget, C's search every tick), summed.
void BM_LatticeOracleRun(benchmark::State& state) {
  const WorldDef& world = TableFourUnicycle();
  const PlannerDef& def = PlannerOfType(world, "oracle");
  RunTimes times;
  for (auto _ : state) {
    const PlayTimes t = PlayRun(world, def, static_cast<int>(times.count));
    times.Add(t.wall / 1000.0, t.cpu / 1000.0);
  }
  times.Report(state);
}
BENCHMARK(BM_LatticeOracleRun)->Unit(benchmark::kMillisecond)->Iterations(20);

}  // namespace
}  // namespace dynav

BENCHMARK_MAIN();
