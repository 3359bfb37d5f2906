// The lidar (src/sim/lidar_scan.cc, disk_estimate.cc, disk_tracker.cc) and
// its rays against a map's cells and the border (src/collision/ray_cast.cc):
// closed forms, brute force against RayBoxEntry, the estimate against the
// truth, and noise, dropout and latency through ObstacleSensor.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "collision/ray_cast.h"
#include "dynav/input_error.h"
#include "dynav/simulation.h"
#include "dynav/validate_world.h"
#include "dynav/world_loader.h"
#include "dynav/world_writer.h"
#include "sim/disk_estimate.h"
#include "sim/disk_tracker.h"
#include "sim/lidar_scan.h"
#include "sim/sensor.h"

namespace dynav {
namespace {

constexpr double kLidarDegree = 3.141592653589793 / 180.0;

Vec2 LidarUnit(double degrees) { return Vec2(std::cos(degrees * kLidarDegree), std::sin(degrees * kLidarDegree)); }

ArenaDef OpenArena(int width, int height) {
  ArenaDef arena;
  arena.width = width;
  arena.height = height;
  return arena;
}

ArenaDef ArenaWithCells(int width, int height, const std::vector<Cell>& cells) {
  ArenaDef arena = OpenArena(width, height);
  arena.blocked.assign(static_cast<size_t>(width) * height, 0);
  for (const Cell& c : cells) arena.blocked[static_cast<size_t>(c.y) * width + c.x] = 1;
  return arena;
}

// --- Rays against cells and the border --------------------------------------

TEST(LidarRayTest, RayCellsEntryIsClosedForm) {
  const ArenaDef arena = ArenaWithCells(20, 20, {Cell{5, 0}, Cell{10, 10}, Cell{3, 7}});
  // Along +x from (0.5, 0.5): the cell [5, 6] x [0, 1] at 4.5.
  RayEntry e = RayCellsEntry(Vec2(0.5, 0.5), Vec2(1, 0), 100, arena);
  ASSERT_TRUE(e.hit);
  EXPECT_NEAR(e.distance, 4.5, 1e-15);
  EXPECT_FALSE(RayCellsEntry(Vec2(0.5, 0.5), Vec2(1, 0), 4.4, arena).hit);  // beyond max_distance
  // A 3-4-5 ray from (0.5, 0.5) to cell (3, 7)'s bottom edge y = 7: s = 6.5 / 0.8 = 8.125, at
  // x = 0.5 + 0.6 * 8.125 = 5.375: past the cell (x in [3, 4]), so no hit on it; (10, 10) is off the line too.
  EXPECT_FALSE(RayCellsEntry(Vec2(0.5, 0.5), Vec2(0.6, 0.8), 100, arena).hit);
  // From (3.5, 0.5) straight up: the bottom edge of (3, 7) at 6.5.
  e = RayCellsEntry(Vec2(3.5, 0.5), Vec2(0, 1), 100, arena);
  ASSERT_TRUE(e.hit);
  EXPECT_NEAR(e.distance, 6.5, 1e-15);
  // Along the diagonal from (8.5, 8.5) into (10, 10) through the corner (10, 10): s = 1.5 sqrt 2.
  const double h = std::sqrt(0.5);
  e = RayCellsEntry(Vec2(8.5, 8.5), Vec2(h, h), 100, arena);
  ASSERT_TRUE(e.hit);
  EXPECT_NEAR(e.distance, 1.5 * std::sqrt(2.0), 1e-12);
  // Two cells meeting at a corner stop a ray through that corner (closed cells).
  const ArenaDef corner = ArenaWithCells(20, 20, {Cell{10, 9}, Cell{9, 10}});
  const Vec2 u = (Vec2(10, 10) - Vec2(8.5, 8.5)).normalized();
  e = RayCellsEntry(Vec2(8.5, 8.5), u, 100, corner);
  ASSERT_TRUE(e.hit);
  EXPECT_NEAR(e.distance, 1.5 * std::sqrt(2.0), 1e-12);
  // No map: nothing.
  EXPECT_FALSE(RayCellsEntry(Vec2(0.5, 0.5), Vec2(1, 0), 100, OpenArena(20, 20)).hit);
}

TEST(LidarRayTest, RayBorderExitIsClosedForm) {
  EXPECT_EQ(RayBorderExit(Vec2(0.5, 0.5), Vec2(1, 0), 20, 10), 19.5);
  EXPECT_EQ(RayBorderExit(Vec2(0.5, 0.5), Vec2(0, -1), 20, 10), 0.5);
  EXPECT_NEAR(RayBorderExit(Vec2(1, 1), Vec2(0.6, 0.8), 20, 10), 9.0 / 0.8, 1e-12);
  EXPECT_NEAR(RayBorderExit(Vec2(19, 1), Vec2(-0.6, -0.8), 20, 10), 1.0 / 0.8, 1e-12);
}

// The cell walk finds the first blocked cell the slow way does: every cell's
// RayBoxEntry, the smallest (to rounding).
TEST(LidarRayTest, RayCellsEntryMatchesEveryCellsRayBoxEntry) {
  std::mt19937_64 rng(2525);
  std::uniform_int_distribution<int> cell(0, 29), percent(0, 99);
  std::uniform_real_distribution<double> angle(-180, 180), reach(1, 40);
  int hits = 0;
  for (int scene = 0; scene < 200; ++scene) {
    std::vector<Cell> cells;
    for (int i = 0; i < 90; ++i) cells.push_back(Cell{cell(rng), cell(rng)});
    const ArenaDef arena = ArenaWithCells(30, 30, cells);
    Cell from{cell(rng), cell(rng)};
    if (arena.IsBlocked(from)) continue;
    for (int ray = 0; ray < 50; ++ray) {
      // A fifth of the rays along the axes and diagonals, where ties happen.
      const double a = percent(rng) < 20 ? 45.0 * (percent(rng) % 8) : angle(rng);
      const Vec2 u = LidarUnit(a);
      const double max_distance = reach(rng);
      const Vec2 o = CellCentre(from);
      RayEntry slow;
      for (int y = 0; y < 30; ++y)
        for (int x = 0; x < 30; ++x) {
          if (!arena.IsBlocked(Cell{x, y})) continue;
          const RayEntry e = RayBoxEntry(o, u, max_distance, Vec2(x, y), Vec2(x + 1, y + 1));
          if (e.hit && (!slow.hit || e.distance < slow.distance)) slow = e;
        }
      const RayEntry fast = RayCellsEntry(o, u, max_distance, arena);
      ASSERT_EQ(fast.hit, slow.hit) << scene << " " << ray << " angle " << a;
      if (fast.hit) {
        EXPECT_EQ(fast.distance, slow.distance) << scene << " " << ray;
        ++hits;
      }
    }
  }
  EXPECT_GT(hits, 1000);
}

// --- The scan -------------------------------------------------------------

SensorPose LidarPose(const Vec2& centre, double heading_degrees, double fov_degrees, double range) {
  SensorPose pose;
  pose.centre = centre;
  pose.heading = heading_degrees * kLidarDegree;
  pose.half_angle = fov_degrees * kLidarDegree / 2.0;
  pose.range = range;
  return pose;
}

TEST(LidarScanTest, BeamsSpreadOverTheFieldOfView) {
  LidarScan scan;
  CastLidar(LidarPose(Vec2(10.5, 10.5), 90, 360, 5), 4, OpenArena(21, 21), {}, &scan);
  ASSERT_EQ(scan.beams(), 4);
  EXPECT_TRUE(scan.wraps);
  EXPECT_NEAR(scan.Angle(0), -90 * kLidarDegree, 1e-15);   // behind
  EXPECT_NEAR(scan.Angle(2), 90 * kLidarDegree, 1e-15);    // along the heading
  for (const double r : scan.ranges) EXPECT_EQ(r, 5.0);   // nothing within range
  CastLidar(LidarPose(Vec2(10.5, 10.5), 0, 90, 50), 3, OpenArena(21, 21), {}, &scan);
  EXPECT_FALSE(scan.wraps);
  EXPECT_NEAR(scan.Angle(0), -45 * kLidarDegree, 1e-15);  // both edges carry a beam
  EXPECT_NEAR(scan.Angle(2), 45 * kLidarDegree, 1e-15);
  // The border: along 0 degrees 10.5 to x = 21; the edges 10.5 sqrt 2.
  EXPECT_NEAR(scan.ranges[1], 10.5, 1e-12);
  EXPECT_NEAR(scan.ranges[0], 10.5 * std::sqrt(2.0), 1e-12);
  EXPECT_EQ(scan.foreground, std::vector<std::uint8_t>(3, 0));  // the border is background
}

// Every beam's range is the smallest of the closed-form entries into every
// shape, bit for bit (the scan skips cells and beams it can prove do not
// matter, and that must change no range), and only an obstacle's return
// nearer than the map's is foreground. Robots at cell centres and anywhere
// in free space (a continuous robot's), cones from 10 to 360 degrees,
// ranges from 1 to 60, one beam to 720.
TEST(LidarScanTest, RangesAreTheNearestShapeAlongEachBeam) {
  std::mt19937_64 rng(77);
  std::uniform_int_distribution<int> cell(0, 39);
  std::uniform_real_distribution<double> coordinate(2, 38), place(0, 40), radius(0.3, 2), heading(-180, 180);
  const double fovs[] = {360, 120, 10, 359.5, 360, 90};
  const double ranges[] = {20, 20, 60, 1, 7.3, 35};
  const int beam_counts[] = {180, 180, 1, 720, 360, 33};
  int scenes = 0;
  for (int scene = 0; scene < 240; ++scene) {
    std::vector<Cell> cells;
    for (int i = 0; i < 80; ++i) cells.push_back(Cell{cell(rng), cell(rng)});
    const ArenaDef arena = ArenaWithCells(40, 40, cells);
    const Vec2 centre = scene % 2 ? CellCentre(Cell{cell(rng), cell(rng)}) : Vec2(place(rng), place(rng));
    const Cell under{static_cast<int>(std::floor(centre.x())), static_cast<int>(std::floor(centre.y()))};
    if (under.x >= 40 || under.y >= 40 || arena.IsBlocked(under)) continue;
    std::vector<ObstacleState> obstacles;
    for (int i = 0; i < 10; ++i)
      obstacles.push_back(ObstacleState{Vec2(coordinate(rng), coordinate(rng)), Vec2::Zero(), radius(rng)});
    const int variant = scene / 2 % 6;
    const SensorPose pose = LidarPose(centre, heading(rng), fovs[variant], ranges[variant]);
    LidarScan scan;
    CastLidar(pose, beam_counts[variant], arena, obstacles, &scan);
    ++scenes;
    for (int k = 0; k < scan.beams(); ++k) {
      const Vec2 u(std::cos(scan.Angle(k)), std::sin(scan.Angle(k)));
      double map = std::min(pose.range, RayBorderExit(pose.centre, u, 40, 40));
      for (const Cell& c : cells) {
        const RayEntry e = RayBoxEntry(pose.centre, u, pose.range, Vec2(c.x, c.y), Vec2(c.x + 1, c.y + 1));
        if (e.hit) map = std::min(map, e.distance);
      }
      double nearest = pose.range;
      for (const ObstacleState& o : obstacles) {
        const RayEntry e = RayDiskEntry(pose.centre, u, o.position, o.radius);
        if (e.hit) nearest = std::min(nearest, e.distance);
      }
      EXPECT_EQ(scan.ranges[k], std::min(map, nearest)) << scene << " beam " << k;
      // Foreground: an obstacle's return nearer than the map's (away from ties).
      if (std::abs(nearest - map) > 1e-9) EXPECT_EQ(scan.foreground[k] != 0, nearest < map) << scene << " beam " << k;
    }
  }
  EXPECT_GT(scenes, 150);  // most robots stood in free space
}

// --- The estimate -----------------------------------------------------------

// A noise-free lidar's disks lie within one beam's resolution of the truth:
// centre and radius within d * spacing for a disk at centre distance d, on
// random scenes without occlusion (obstacles apart in angle, no cells).
TEST(DiskEstimateTest, NoiseFreeEstimatesLieWithinOneBeamOfTheTruth) {
  std::mt19937_64 rng(909);
  std::uniform_real_distribution<double> distance(3, 28), radius(0.3, 2.5), heading(-180, 180), turn(0, 1);
  int checked = 0, fitted = 0;
  for (int scene = 0; scene < 300; ++scene) {
    const int beams = scene % 3 == 0 ? 360 : scene % 3 == 1 ? 90 : 720;
    const SensorPose pose = LidarPose(Vec2(50.5, 50.5), heading(rng), 360, 30);
    // Up to six disks in six separate sectors of 60 degrees.
    std::vector<ObstacleState> obstacles;
    for (int i = 0; i < 6; ++i) {
      const double d = distance(rng), r = std::min(radius(rng), 0.4 * d);
      const double half = std::asin(r / d) / kLidarDegree;
      const double a = 60.0 * i + half + (60.0 - 2.0 * half - 4.0 * 360.0 / beams) * turn(rng);
      if (60.0 - 2.0 * half < 8.0 * 360.0 / beams) continue;
      obstacles.push_back(ObstacleState{pose.centre + d * LidarUnit(a), Vec2::Zero(), r});
    }
    LidarScan scan;
    CastLidar(pose, beams, OpenArena(101, 101), obstacles, &scan);
    std::vector<DiskEstimate> disks;
    EstimateDisks(pose, scan, 2.5, &disks);
    for (size_t i = 0; i < obstacles.size(); ++i) {
      const ObstacleState& o = obstacles[i];
      int hit_beams = 0;
      for (const int h : scan.hit) hit_beams += h == static_cast<int>(i);
      if (hit_beams == 0) continue;  // between two beams: unseen
      const double resolution = (o.position - pose.centre).norm() * scan.spacing;
      const auto nearest = std::min_element(disks.begin(), disks.end(), [&](const DiskEstimate& a, const DiskEstimate& b) {
        return (a.centre - o.position).norm() < (b.centre - o.position).norm();
      });
      ASSERT_NE(nearest, disks.end());
      EXPECT_EQ(nearest->beams, hit_beams) << scene << " obstacle " << i;
      EXPECT_LE((nearest->centre - o.position).norm(), resolution) << scene << " obstacle " << i << " beams " << hit_beams;
      EXPECT_LE(std::abs(nearest->radius - o.radius), resolution) << scene << " obstacle " << i;
      ++checked;
      fitted += hit_beams >= 3 && (nearest->centre - o.position).norm() < 1e-6;
    }
    EXPECT_EQ(disks.size(), static_cast<size_t>(std::count_if(obstacles.begin(), obstacles.end(), [&](const ObstacleState& o) {
                const size_t i = static_cast<size_t>(&o - obstacles.data());
                return std::count(scan.hit.begin(), scan.hit.end(), static_cast<int>(i)) > 0;
              })))
        << scene;
  }
  EXPECT_GT(checked, 1000);
  EXPECT_GT(fitted, checked / 2);  // most are fitted exactly, not from their width
}

TEST(DiskEstimateTest, AClusterAcrossTheFirstBeamIsOne) {
  // Beam 0 points behind the heading (180 degrees); a disk there straddles
  // the seam of the circle.
  const SensorPose pose = LidarPose(Vec2(20.5, 20.5), 0, 360, 20);
  LidarScan scan;
  CastLidar(pose, 360, OpenArena(41, 41), {ObstacleState{Vec2(12.5, 20.5), Vec2::Zero(), 1.0}}, &scan);
  std::vector<DiskEstimate> disks;
  EstimateDisks(pose, scan, 2.5, &disks);
  ASSERT_EQ(disks.size(), 1u);
  EXPECT_NEAR(disks[0].centre.x(), 12.5, 1e-9);
  EXPECT_NEAR(disks[0].centre.y(), 20.5, 1e-9);
  EXPECT_NEAR(disks[0].radius, 1.0, 1e-9);
}

TEST(DiskTrackerTest, MatchedEstimatesKeepTheirIdAndGetAVelocity) {
  DiskTracker tracker(3.0);
  std::vector<SensedObstacle> out;
  const auto disk = [](double x, double y) { return DiskEstimate{Vec2(x, y), 1.0, 0, 3}; };
  tracker.Update(0, {disk(10, 10), disk(20, 10)}, &out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].velocity, Vec2::Zero());
  tracker.Update(1, {disk(21, 10.5), disk(10.5, 9)}, &out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].id, 1);
  EXPECT_EQ(out[0].velocity, Vec2(1, 0.5));
  EXPECT_EQ(out[1].id, 0);
  EXPECT_EQ(out[1].velocity, Vec2(0.5, -1));
  // Replacing tick 1 gives the same; one beyond the gate starts a track.
  tracker.Update(1, {disk(21, 10.5), disk(10.5, 9)}, &out);
  EXPECT_EQ(out[0].id, 1);
  tracker.Update(2, {disk(30, 10.5)}, &out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].id, 2);
  EXPECT_EQ(out[0].velocity, Vec2::Zero());
}

// --- Through the sensor: velocity, noise, dropout, latency ----------------

WorldDef LidarWorld(const std::string& sensor_keys) {
  return LoadWorldFromString("name: l\narena: {width: 60, height: 60}\nrobot: {start: [30, 30], goal: [58, 30], "
                             "sensor: {type: lidar, range: 25, beams: 360" + sensor_keys +
                                 "}}\nobstacles: {count: 0, max_speed: 1}\nplanners: {A: {type: astar}}\n",
                             "inline.yaml");
}

// Two disks moving at constant velocity, seen from the start cell.
std::vector<ObstacleState> MovingPair(int tick) {
  return {ObstacleState{Vec2(40 + 0.5 * tick, 30.5), Vec2(0.5, 0), 1.5},
          ObstacleState{Vec2(30.5, 20 - 0.25 * tick), Vec2(0, -0.25), 1.0}};
}

TEST(LidarSensorTest, ANoiseFreeLidarEstimatesPositionAndVelocity) {
  const WorldDef world = LidarWorld("");
  ObstacleSensor sensor(world, world.planners[0]);
  std::vector<SensedObstacle> out;
  for (int tick = 0; tick < 5; ++tick) {
    sensor.Sense(1, tick, world.robot.start, MovingPair(tick), &out);
    ASSERT_EQ(out.size(), 2u) << tick;
    ASSERT_EQ(sensor.delayed_ranges().size(), 360u);
    const std::vector<ObstacleState> pair = MovingPair(tick);
    for (const SensedObstacle& s : out) {
      const ObstacleState& truth = pair[s.position.y() > 25 ? 0 : 1];
      EXPECT_NEAR((s.position - truth.position).norm(), 0.0, 1e-6) << tick;
      EXPECT_NEAR(s.radius, truth.radius, 1e-6);
      if (tick > 0) EXPECT_NEAR((s.velocity - truth.velocity).norm(), 0.0, 1e-6) << tick;
    }
  }
}

TEST(LidarSensorTest, NoiseDropoutAndLatencyApplyToTheLidarToo) {
  const WorldDef clean = LidarWorld("");
  const WorldDef noisy = LidarWorld(", noise: {position: 0.5, velocity: 0.25}");
  const WorldDef dropped = LidarWorld(", dropout: 1");
  const WorldDef late = LidarWorld(", latency: 2");
  ObstacleSensor a(clean, clean.planners[0]), b(noisy, noisy.planners[0]), c(dropped, dropped.planners[0]),
      d(late, late.planners[0]);
  std::vector<std::vector<SensedObstacle>> clean_by_tick;
  std::vector<SensedObstacle> out;
  double moved = 0.0;
  for (int tick = 0; tick < 6; ++tick) {
    a.Sense(7, tick, clean.robot.start, MovingPair(tick), &out);
    clean_by_tick.push_back(out);
    b.Sense(7, tick, noisy.robot.start, MovingPair(tick), &out);
    ASSERT_EQ(out.size(), 2u);
    for (size_t i = 0; i < 2; ++i) moved += (out[i].position - clean_by_tick[tick][i].position).norm();
    c.Sense(7, tick, dropped.robot.start, MovingPair(tick), &out);
    EXPECT_TRUE(out.empty());
    EXPECT_EQ(c.delayed_ranges().size(), 360u);  // the scan itself still arrives
    d.Sense(7, tick, late.robot.start, MovingPair(tick), &out);
    if (tick < 2) {
      EXPECT_TRUE(out.empty());
      EXPECT_TRUE(d.delayed_ranges().empty());
      continue;
    }
    ASSERT_EQ(out.size(), 2u);
    for (size_t i = 0; i < 2; ++i) EXPECT_EQ(out[i].position, clean_by_tick[tick - 2][i].position) << tick;
  }
  EXPECT_GT(moved / 12.0, 0.2);  // mean displacement of sigma 0.5 per axis: about 0.63
}

TEST(LidarSensorTest, AMapCellHidesWhatIsBehindIt) {
  const WorldDef world = LoadWorldFromString(
      "name: m\narena: {map: " DYNAV_SOURCE_DIR "/worlds/maps/random-64-64-10.map}\n"
      "robot: {start: [1, 1], goal: [62, 62], sensor: {type: lidar, range: 30, beams: 360, fov: 360}}\n"
      "obstacles: {count: 0}\nplanners: {A: {type: astar}}\n",
      "inline.yaml");
  ObstacleSensor sensor(world, world.planners[0]);
  std::vector<SensedObstacle> out;
  sensor.Sense(1, 0, world.robot.start, {}, &out);
  EXPECT_TRUE(out.empty());  // static cells are background, never obstacles
  for (const double r : sensor.delayed_ranges()) EXPECT_LE(r, 30.0);
}

// --- The world file -----------------------------------------------------------

TEST(LidarWorldTest, KeysLoadAndWorldYamlWritesThemBack) {
  const WorldDef world = LidarWorld(", fov: 270, noise: {position: 0.1}, latency: 1");
  const SensorDef& s = world.robot.sensor;
  EXPECT_EQ(s.type, SensorType::kLidar);
  EXPECT_EQ(s.radius, 25.0);
  EXPECT_EQ(s.beams, 360);
  EXPECT_EQ(s.fov, 270.0);
  EXPECT_EQ(world.planners[0].sensing.sensing_radius, 25.0);
  const std::string text = FormatWorldYaml(world);
  EXPECT_NE(text.find("  sensor:\n    type: lidar\n    range: 25\n    fov: 270\n    beams: 360\n"), std::string::npos)
      << text;
  const WorldDef again = LoadWorldFromString(text, "inline.yaml");
  EXPECT_EQ(FirstDifference(world, again).name, "");
  EXPECT_EQ(FormatWorldYaml(again), text);
}

TEST(LidarWorldTest, ValidateWorldChecksTheBeams) {
  WorldDef world = LidarWorld("");
  world.robot.sensor.beams = 0;
  EXPECT_THROW(ValidateWorld(world), InputError);
  world.robot.sensor.beams = 5000;
  EXPECT_THROW(ValidateWorld(world), InputError);
  world.robot.sensor.beams = 4096;
  EXPECT_NO_THROW(ValidateWorld(world));
}

TEST(LidarRunTest, EveryPlannerTypeRunsWithALidarAndReplays) {
  const WorldDef world = LoadWorldFromString(
      "name: lidar\nseed: 5\nmax_ticks: 300\narena: {map: " DYNAV_SOURCE_DIR "/worlds/maps/random-64-64-10.map}\n"
      "robot: {start: [1, 1], goal: [62, 62], sensor: {type: lidar, range: 20, beams: 180, fov: 270, "
      "noise: {position: 0.2}, dropout: 0.1, latency: 1}}\n"
      "obstacles: {count: 12, radius: 0.9}\n"
      "planners: {A: {type: astar}, B: {type: astar-apf}, C: {type: predictive}, O: {type: oracle}}\n",
      "inline.yaml");
  for (const PlannerDef& planner : world.planners) {
    const RunRecord a = SimulateRun(world, planner, 0), b = SimulateRun(world, planner, 0);
    EXPECT_GT(a.ticks, 0) << planner.name;
    EXPECT_EQ(a.outcome, b.outcome) << planner.name;
    EXPECT_EQ(a.ticks, b.ticks) << planner.name;
    EXPECT_EQ(a.distance, b.distance) << planner.name;
  }
}

}  // namespace
}  // namespace dynav
