// What one sensing tick costs: the disk sensor and the exact cone (fov) on
// a map world with 20 obstacles (worlds/maps-random-64-64-10.yaml's map,
// 10 % of its cells blocked).
//
//   build/bench/sensor_bench --benchmark_counters_tabular=true
//
// Each iteration senses the 20 obstacles of one placement (runs 0-19 in
// turn) from the robot's start [1, 1] and from a free cell near the map's
// centre, heading along the diagonal; range 15 (the paper's), the cone
// range(0) degrees (0: the disk sensor). BM_LidarTick: a lidar's whole
// tick, below.
#include <benchmark/benchmark.h>

#include "dynav/simulation.h"
#include "dynav/world_loader.h"
#include "sim/sensor.h"

namespace dynav {
namespace {

WorldDef SensorBenchWorld() {
  WorldDef world = LoadWorld(DYNAV_SOURCE_DIR "/worlds/maps-random-64-64-10.yaml");
  world.obstacles.count = 20;
  return world;
}

void BM_SenseTick(benchmark::State& state) {
  static const WorldDef world = SensorBenchWorld();
  std::vector<std::vector<ObstacleState>> placements;
  for (int run = 0; run < 20; ++run) {
    std::vector<ObstacleState> states;
    for (const ObstacleSpec& s : PlaceObstacles(world, run))
      states.push_back(ObstacleState{s.position, s.velocity, s.radius});
    placements.push_back(states);
  }
  SensorDef sensor = world.robot.sensor;
  sensor.type = state.range(0) == 0 ? SensorType::kDisk : SensorType::kFov;
  sensor.fov = state.range(0) == 0 ? 360.0 : static_cast<double>(state.range(0));
  Cell centre{32, 32};
  while (world.arena.IsBlocked(centre)) ++centre.x;
  const Cell cells[2] = {world.robot.start, centre};
  std::vector<SensedObstacle> seen;
  size_t i = 0;
  double sensed = 0;
  for (auto _ : state) {
    SensorPose pose;
    pose.centre = CellCentre(cells[i % 2]);
    pose.heading = 0.7853981633974483;
    pose.half_angle = sensor.fov * 3.141592653589793 / 360.0;
    pose.range = 15.0;
    SeeObstacles(sensor, pose, world.arena, placements[i % 20], &seen);
    benchmark::DoNotOptimize(seen.data());
    sensed += static_cast<double>(seen.size());
    ++i;
  }
  state.counters["seen"] = benchmark::Counter(sensed / static_cast<double>(state.iterations()));
}
BENCHMARK(BM_SenseTick)->Arg(0)->Arg(90)->Arg(360)->Unit(benchmark::kMicrosecond);

// One lidar tick as a planner's sensor plays it (ObstacleSensor::Sense):
// range(0) beams over 360 degrees, range(1) units of range, cast against
// the 20 obstacles, the map's cells and the border, the returns grouped
// and fitted into disks, matched to the last tick's. The robot stands on
// the two cells above in turn, the obstacles of runs 0-19 in turn.
void BM_LidarTick(benchmark::State& state) {
  static const WorldDef base = SensorBenchWorld();
  WorldDef world = base;
  world.robot.sensor.type = SensorType::kLidar;
  world.robot.sensor.beams = static_cast<int>(state.range(0));
  world.robot.sensor.radius = static_cast<double>(state.range(1));
  PlannerDef planner = world.planners.at(0);
  planner.sensing.sensing_radius = world.robot.sensor.radius;
  std::vector<std::vector<ObstacleState>> placements;
  for (int run = 0; run < 20; ++run) {
    std::vector<ObstacleState> states;
    for (const ObstacleSpec& s : PlaceObstacles(world, run))
      states.push_back(ObstacleState{s.position, s.velocity, s.radius});
    placements.push_back(states);
  }
  Cell centre{32, 32};
  while (world.arena.IsBlocked(centre)) ++centre.x;
  const Cell cells[2] = {world.robot.start, centre};
  ObstacleSensor sensor(world, planner);
  std::vector<SensedObstacle> seen;
  int tick = 0;
  double sensed = 0;
  for (auto _ : state) {
    sensor.Sense(1, tick, cells[tick % 2], placements[static_cast<size_t>(tick % 20)], &seen);
    benchmark::DoNotOptimize(seen.data());
    sensed += static_cast<double>(seen.size());
    ++tick;
  }
  state.counters["seen"] = benchmark::Counter(sensed / static_cast<double>(state.iterations()));
}
BENCHMARK(BM_LidarTick)->Args({360, 15})->Args({360, 30})->Args({720, 15})->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace dynav

BENCHMARK_MAIN();
