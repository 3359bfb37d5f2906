// How the cost of a tick grows with the arena side and the obstacle count
// (issue 7): planners A and B against bare Box2D stepping of the same
// obstacles, on worlds/scale/arena-<side>-obstacles-<n>.yaml.
//
//   build/bench/scale_bench --benchmark_counters_tabular=true
//
// Each benchmark reports `per_tick`, seconds per simulated tick; A and B also
// report `ratio`, their per_tick over the bare physics of the same world
// measured just before them. scripts/scale_results.sh turns the output into
// bench/results/<machine>/scale.csv.
#include <benchmark/benchmark.h>

#include <time.h>

#include <algorithm>
#include <map>
#include <string>
#include <utility>

#include "dynav/simulation.h"
#include "dynav/world_loader.h"
#include "physics/physics_world.h"

namespace dynav {
namespace {

// Ticks simulated per run at most, so the largest arenas (3000 ticks to
// cross) stay within a few seconds per benchmark; the robot is then still on
// its way, among obstacles, as in the rest of the run.
constexpr int kTicksPerRun = 200;
// Runs 0..kRuns-1, each once per benchmark: every planner and repetition
// does the same work, and the figures do not rest on one obstacle layout.
constexpr int kRuns = 10;

struct ScaleCase {
  int side;
  int obstacles;
};

// 100 x 100 has no room for 1000 disks of radius 1.5 (70 % of its area).
constexpr ScaleCase kCases[] = {
    {100, 5},  {100, 50},  {100, 200},  {200, 5},   {200, 50},   {200, 200},   {200, 1000},
    {500, 5},  {500, 50},  {500, 200},  {500, 1000}, {1000, 5},  {1000, 50},   {1000, 200},
    {1000, 1000}};

const WorldDef& ScaleWorld(int side, int obstacles) {
  static std::map<std::pair<int, int>, WorldDef> worlds;
  auto it = worlds.find({side, obstacles});
  if (it == worlds.end()) {
    WorldDef world = LoadWorld(std::string(DYNAV_SOURCE_DIR "/worlds/scale/arena-") +
                               std::to_string(side) + "-obstacles-" + std::to_string(obstacles) +
                               ".yaml");
    world.max_ticks = std::min(world.max_ticks, kTicksPerRun);
    it = worlds.emplace(std::make_pair(side, obstacles), std::move(world)).first;
  }
  return it->second;
}

// Bare physics per tick of each world, for the ratios of A and B.
std::map<std::pair<int, int>, double>& BarePerTick() {
  static std::map<std::pair<int, int>, double> seconds;
  return seconds;
}

benchmark::Counter PerTick(double ticks) {
  return benchmark::Counter(ticks, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// CPU time of this thread, seconds: what Google Benchmark's rates divide by,
// read here too so the ratio can be formed inside the benchmark.
double ThreadSeconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Bare physics: run 0's obstacles stepped `substeps` times per tick, nothing
// else.
void BM_BarePhysics(benchmark::State& state) {
  const int side = static_cast<int>(state.range(0));
  const int obstacles = static_cast<int>(state.range(1));
  const WorldDef& world = ScaleWorld(side, obstacles);
  PhysicsWorld physics(world, PlaceObstacles(world, 0));
  const int substeps = world.physics.substeps;
  const double start = ThreadSeconds();
  for (auto _ : state) {
    for (int s = 0; s < substeps; ++s) physics.Step(1.0 / substeps);
  }
  const double ticks = static_cast<double>(state.iterations());
  BarePerTick()[{side, obstacles}] = (ThreadSeconds() - start) / ticks;
  state.counters["per_tick"] = PerTick(ticks);
  state.counters["ticks"] = ticks;
}

// Whole runs (up to kTicksPerRun ticks each) of planner A (0) or B (1).
void BM_PlannerTick(benchmark::State& state) {
  const int side = static_cast<int>(state.range(0));
  const int obstacles = static_cast<int>(state.range(1));
  const WorldDef& world = ScaleWorld(side, obstacles);
  const PlannerDef& planner = world.planners[static_cast<size_t>(state.range(2))];
  double ticks = 0;
  int run = 0;
  const double start = ThreadSeconds();
  for (auto _ : state) {
    ticks += SimulateRun(world, planner, run).ticks;
    ++run;
  }
  const double per_tick = (ThreadSeconds() - start) / ticks;
  state.SetLabel(planner.name);
  state.counters["per_tick"] = PerTick(ticks);
  state.counters["ticks"] = ticks;
  const auto bare = BarePerTick().find({side, obstacles});
  if (bare != BarePerTick().end()) state.counters["ratio"] = per_tick / bare->second;
}

void RegisterScaleBenchmarks() {
  for (const ScaleCase& c : kCases) {
    benchmark::RegisterBenchmark("BM_BarePhysics", BM_BarePhysics)
        ->Args({c.side, c.obstacles})
        ->Unit(benchmark::kMicrosecond);
    for (int planner = 0; planner < 2; ++planner) {
      benchmark::RegisterBenchmark("BM_PlannerTick", BM_PlannerTick)
          ->Args({c.side, c.obstacles, planner})
          ->Iterations(kRuns)
          ->Unit(benchmark::kMillisecond);
    }
  }
}

}  // namespace
}  // namespace dynav

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  dynav::RegisterScaleBenchmarks();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
