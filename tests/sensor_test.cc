// The sensor (src/sim/sensor.cc) and its ray casts (src/collision/ray_cast.cc):
// closed forms and brute force for the rays, scenes worked by hand for the
// cone's occlusion, and the draws of noise, dropout and latency.
#include "sim/sensor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "base/random.h"
#include "collision/ray_cast.h"
#include "dynav/simulation.h"
#include "dynav/world_loader.h"
#include "dynav/world_writer.h"

namespace dynav {
namespace {

constexpr double kDegree = 3.141592653589793 / 180.0;

Vec2 UnitAt(double degrees) { return Vec2(std::cos(degrees * kDegree), std::sin(degrees * kDegree)); }

// --- Rays ---------------------------------------------------------------

TEST(RayCastTest, RayDiskEntryIsClosedForm) {
  const Vec2 o(0, 0), x(1, 0);
  EXPECT_NEAR(RayDiskEntry(o, x, Vec2(5, 0), 1).distance, 4.0, 1e-15);
  // 0.6 off the axis: the chord's half-length is sqrt(1 - 0.36) = 0.8.
  const RayEntry off = RayDiskEntry(o, x, Vec2(5, 0.6), 1);
  ASSERT_TRUE(off.hit);
  EXPECT_NEAR(off.distance, 4.2, 1e-14);
  // A 3-4-5 diagonal: centre (3, 4) at distance 5 along (0.6, 0.8), radius 2.
  EXPECT_NEAR(RayDiskEntry(o, Vec2(0.6, 0.8), Vec2(3, 4), 2).distance, 3.0, 1e-14);
  EXPECT_FALSE(RayDiskEntry(o, x, Vec2(5, 1), 1).hit);     // tangent: no interior point
  EXPECT_FALSE(RayDiskEntry(o, x, Vec2(5, 1.01), 1).hit);  // passes by
  EXPECT_FALSE(RayDiskEntry(o, x, Vec2(-5, 0), 1).hit);    // behind
  const RayEntry inside = RayDiskEntry(Vec2(5.5, 0), x, Vec2(5, 0), 1);
  ASSERT_TRUE(inside.hit);
  EXPECT_EQ(inside.distance, 0.0);
}

TEST(RayCastTest, RayDiskEntryMatchesBruteForceOnRandomRays) {
  std::mt19937_64 rng(25);
  std::uniform_real_distribution<double> coordinate(-10, 10), radius(0.1, 4), angle(-180, 180);
  int hits = 0;
  for (int i = 0; i < 500; ++i) {
    const Vec2 origin(coordinate(rng), coordinate(rng)), centre(coordinate(rng), coordinate(rng));
    const double r = radius(rng);
    if ((origin - centre).norm() <= r) continue;
    // Aimed within twice the disk's half-angle of its centre: about half hit.
    const Vec2 d = centre - origin;
    const double half = std::asin(std::min(1.0, r / d.norm())) / kDegree;
    const Vec2 u = UnitAt(std::atan2(d.y(), d.x()) / kDegree + 2.0 * half * angle(rng) / 180.0);
    const RayEntry e = RayDiskEntry(origin, u, centre, r);
    // Brute force: the first sample of a 1e-4 march that lies inside.
    double first = -1.0;
    for (double s = 0.0; s <= 40.0 && first < 0.0; s += 1e-4)
      if ((origin + s * u - centre).norm() < r) first = s;
    ASSERT_EQ(e.hit, first >= 0.0) << i;
    if (!e.hit) continue;
    ++hits;
    EXPECT_LE(e.distance, first + 1e-12) << i;
    EXPECT_GT(e.distance, first - 1e-4 - 1e-12) << i;
  }
  EXPECT_GT(hits, 150);
}

TEST(RayCastTest, RayBoxEntryIsClosedForm) {
  const Vec2 lo(2, 0), hi(3, 1);
  EXPECT_NEAR(RayBoxEntry(Vec2(0, 0.5), Vec2(1, 0), 10, lo, hi).distance, 2.0, 1e-15);
  // (0, 0) along the diagonal enters the cell (1, 1) at its corner: sqrt(2).
  const Vec2 diagonal = Vec2(1, 1).normalized();
  EXPECT_NEAR(RayBoxEntry(Vec2(0, 0), diagonal, 10, Vec2(1, 1), Vec2(2, 2)).distance, std::sqrt(2.0), 1e-14);
  // Slope 1/2 from (0, 0.5): meets x = 2 at y = 1.5, inside the cell (2, 1).
  const Vec2 slope = Vec2(2, 1).normalized();
  EXPECT_NEAR(RayBoxEntry(Vec2(0, 0.5), slope, 10, Vec2(2, 1), Vec2(3, 2)).distance, std::sqrt(5.0), 1e-14);
  // Along an edge, and through a corner only: the closed box is reached.
  EXPECT_NEAR(RayBoxEntry(Vec2(0, 1), Vec2(1, 0), 10, Vec2(2, 1), Vec2(3, 2)).distance, 2.0, 1e-15);
  const RayEntry corner = RayBoxEntry(Vec2(0, 2), Vec2(1, -1).normalized(), 10, Vec2(1, 1), Vec2(2, 2));
  ASSERT_TRUE(corner.hit);
  EXPECT_NEAR(corner.distance, std::sqrt(2.0), 1e-14);
  EXPECT_FALSE(RayBoxEntry(Vec2(0, 1.999), Vec2(1, -1).normalized(), 10, Vec2(1, 1), Vec2(2, 2)).hit);
  EXPECT_FALSE(RayBoxEntry(Vec2(0, 0.5), Vec2(1, 0), 1.99, lo, hi).hit);  // stops short
  EXPECT_FALSE(RayBoxEntry(Vec2(0, 0.5), Vec2(-1, 0), 10, lo, hi).hit);   // away
}

TEST(RayCastTest, RayBoxEntryMatchesBruteForceOnRandomRays) {
  std::mt19937_64 rng(26);
  std::uniform_real_distribution<double> coordinate(-5, 5), angle(-180, 180);
  std::uniform_int_distribution<int> cell(-3, 3);
  int hits = 0;
  for (int i = 0; i < 500; ++i) {
    const Vec2 lo(cell(rng), cell(rng)), hi = lo + Vec2(1, 1);
    const Vec2 origin(coordinate(rng), coordinate(rng));
    const bool inside = origin.x() >= lo.x() && origin.x() <= hi.x() && origin.y() >= lo.y() && origin.y() <= hi.y();
    const Vec2 u = UnitAt(angle(rng));
    const RayEntry e = RayBoxEntry(origin, u, 12, lo, hi);
    double first = -1.0;
    for (double s = 0.0; s <= 12.0 && first < 0.0; s += 1e-4) {
      const Vec2 p = origin + s * u;
      if (p.x() >= lo.x() && p.x() <= hi.x() && p.y() >= lo.y() && p.y() <= hi.y()) first = s;
    }
    ASSERT_EQ(e.hit, first >= 0.0) << i;
    if (!e.hit) continue;
    ++hits;
    if (inside) EXPECT_EQ(e.distance, 0.0);
    EXPECT_LE(e.distance, first + 1e-12) << i;
    EXPECT_GT(e.distance, first - 1e-4 - 1e-12) << i;
  }
  EXPECT_GT(hits, 25);
}

// --- The cone: scenes worked by hand ------------------------------------

ArenaDef SensorArena(int side = 40) {
  ArenaDef arena;
  arena.width = side;
  arena.height = side;
  return arena;
}

void BlockCell(ArenaDef* arena, int x, int y) {
  if (arena->blocked.empty()) arena->blocked.assign(static_cast<size_t>(arena->width) * arena->height, 0);
  arena->blocked[static_cast<size_t>(y) * arena->width + x] = 1;
}

SensorPose ConePose(const Vec2& centre, double heading_degrees = 0.0, double fov_degrees = 360.0,
                double range = 15.0) {
  SensorPose pose;
  pose.centre = centre;
  pose.heading = heading_degrees * kDegree;
  pose.half_angle = fov_degrees * kDegree / 2.0;
  pose.range = range;
  return pose;
}

ObstacleState StillDisk(double x, double y, double r) { return ObstacleState{Vec2(x, y), Vec2::Zero(), r}; }

TEST(ConeSensorTest, AWallCellHidesTheObstacleBehindIt) {
  // Robot at (2.5, 10.5), obstacle of radius 1 at (10.5, 10.5): seen from
  // within 7.2 degrees (asin(1/8)). Cells x = 6, y = 8..12 span -35.5 to
  // 35.5 degrees from x = 6 on.
  ArenaDef arena = SensorArena();
  const std::vector<ObstacleState> obstacles = {StillDisk(10.5, 10.5, 1)};
  const SensorPose pose = ConePose(Vec2(2.5, 10.5));
  EXPECT_TRUE(ConeSees(pose, arena, obstacles, 0));
  for (int y = 8; y <= 12; ++y) BlockCell(&arena, 6, y);
  EXPECT_FALSE(ConeSees(pose, arena, obstacles, 0));
  // One cell alone (y = 10, -8 to 8 degrees at x = 6, wider than the disk's
  // 7.2 from x = 7 on) hides it too.
  ArenaDef one = SensorArena();
  BlockCell(&one, 6, 10);
  EXPECT_FALSE(ConeSees(pose, one, obstacles, 0));
  // The cell above the sight line (y = 11: from atan(0.5/4.5) = 6.3 degrees
  // up) leaves the lower part of the disk in view.
  ArenaDef above = SensorArena();
  BlockCell(&above, 6, 11);
  EXPECT_TRUE(ConeSees(pose, above, obstacles, 0));
}

TEST(ConeSensorTest, TwoCellsMeetingAtACornerLetNoRayThrough) {
  // From (2.5, 2.5) the diagonal passes the corner (5, 5) where the cells
  // (4, 5) and (5, 4) meet; every other ray toward the disk at (9.5, 9.5)
  // (45 +- 2.9 degrees) crosses one of them. Touching blocks: hidden.
  ArenaDef arena = SensorArena(20);
  BlockCell(&arena, 4, 5);
  BlockCell(&arena, 5, 4);
  const std::vector<ObstacleState> obstacles = {StillDisk(9.5, 9.5, 0.5)};
  EXPECT_FALSE(ConeSees(ConePose(Vec2(2.5, 2.5)), arena, obstacles, 0));
  ArenaDef one = SensorArena(20);
  BlockCell(&one, 4, 5);
  EXPECT_TRUE(ConeSees(ConePose(Vec2(2.5, 2.5)), one, obstacles, 0));
}

TEST(ConeSensorTest, ANearerObstacleHidesTheOneBehind) {
  // From (10.5, 10.5): a disk of radius 1.5 at 4 units (22 degrees each
  // side) in front of one of radius 1 at 10 units (5.7 degrees each side).
  const std::vector<ObstacleState> obstacles = {StillDisk(14.5, 10.5, 1.5), StillDisk(20.5, 10.5, 1)};
  const SensorPose pose = ConePose(Vec2(10.5, 10.5));
  EXPECT_TRUE(ConeSees(pose, SensorArena(), obstacles, 0));
  EXPECT_FALSE(ConeSees(pose, SensorArena(), obstacles, 1));
  // Behind the robot, the same pair hides nothing.
  EXPECT_TRUE(ConeSees(pose, SensorArena(), {StillDisk(14.5, 10.5, 1.5), StillDisk(4.5, 10.5, 1)}, 1));
}

TEST(ConeSensorTest, AHalfHiddenObstacleIsSeen) {
  // The target at (20.5, 10.5), radius 1, spans -5.7 to 5.7 degrees. A disk
  // of radius 0.5 at (14.5, 11), at 7.125 degrees and 4.03 units, spans
  // 0 to 14.25 degrees: the target's upper half is hidden, its lower half
  // in view.
  const SensorPose pose = ConePose(Vec2(10.5, 10.5));
  const ObstacleState target = StillDisk(20.5, 10.5, 1);
  EXPECT_TRUE(ConeSees(pose, SensorArena(), {target, StillDisk(14.5, 11.0, 0.5)}, 0));
  // Its mirror image below hides the lower half; radius 0.55 each and
  // the two overlap across the sight line: hidden.
  EXPECT_FALSE(ConeSees(pose, SensorArena(), {target, StillDisk(14.5, 11.0, 0.55), StillDisk(14.5, 10.0, 0.55)}, 0));
  // A gap of 0.2 between them (radius 0.4 at y = 11 and 10) lets a
  // narrow fan of rays through: seen.
  EXPECT_TRUE(ConeSees(pose, SensorArena(), {target, StillDisk(14.5, 11.0, 0.4), StillDisk(14.5, 10.0, 0.4)}, 0));
}

TEST(ConeSensorTest, TheConeEdgeCutsAtTheDisk) {
  // Heading 0, fov 90: the cone is -45 .. 45 degrees.
  const SensorPose pose = ConePose(Vec2(20.5, 20.5), 0.0, 90.0);
  const auto seen_at = [&](double degrees, double distance) {
    const Vec2 c = pose.centre + distance * UnitAt(degrees);
    return ConeSees(pose, SensorArena(), {StillDisk(c.x(), c.y(), 1)}, 0);
  };
  EXPECT_TRUE(seen_at(0, 8));
  EXPECT_TRUE(seen_at(45, 8));   // centred on the edge
  EXPECT_TRUE(seen_at(52, 8));   // spans 44.8 .. 59.2 degrees (asin(1/8) = 7.18)
  EXPECT_FALSE(seen_at(53, 8));  // spans 45.8 .. 60.2
  EXPECT_TRUE(seen_at(-52, 8));
  EXPECT_FALSE(seen_at(-53, 8));
  EXPECT_FALSE(seen_at(180, 8));
  EXPECT_TRUE(ConeSees(ConePose(pose.centre, 0.0, 360.0), SensorArena(), {StillDisk(12.5, 20.5, 1)}, 0));
  // The cone wraps through 180 degrees: heading 170, fov 40 sees -170.
  EXPECT_TRUE(ConeSees(ConePose(pose.centre, 170.0, 40.0), SensorArena(),
                       {StillDisk(20.5 + 8 * std::cos(-170 * kDegree), 20.5 + 8 * std::sin(-170 * kDegree), 1)}, 0));
}

TEST(ConeSensorTest, RangeIsTheDiskSensors) {
  const SensorPose pose = ConePose(Vec2(20.5, 20.5), 0.0, 90.0, 15.0);
  EXPECT_TRUE(ConeSees(pose, SensorArena(), {StillDisk(20.5 + 15.5, 20.5, 1)}, 0));   // nearest point 14.5
  EXPECT_FALSE(ConeSees(pose, SensorArena(), {StillDisk(20.5 + 16.0, 20.5, 1)}, 0));  // nearest point 15
}

TEST(ConeSensorTest, Fov360WithoutOccludersIsTheDiskSensor) {
  std::mt19937_64 rng(27);
  std::uniform_real_distribution<double> coordinate(0.5, 39.5), radius(0.2, 3), angle(-180, 180);
  int seen = 0;
  for (int i = 0; i < 20000; ++i) {
    const SensorPose pose = ConePose(Vec2(coordinate(rng), coordinate(rng)), angle(rng), 360.0, 15.0);
    ObstacleState o = StillDisk(coordinate(rng), coordinate(rng), radius(rng));
    // Every fourth case on the range's edge, to the last bit.
    if (i % 4 == 0) {
      const Vec2 u = UnitAt(angle(rng));
      o.position = pose.centre + (pose.range + o.radius) * u;
    }
    const bool disk = InDiskRange(pose, o);
    seen += disk;
    ASSERT_EQ(ConeSees(pose, SensorArena(), {o}, 0), disk) << i;
  }
  EXPECT_GT(seen, 1000);
}

// An independent ray test for the brute force: entry by the perpendicular
// foot, occluders by the distance from a centre to the segment, cells by
// closed-slab clipping, all written out here.
bool BruteRayClear(const SensorPose& pose, const ArenaDef& arena, const std::vector<ObstacleState>& obstacles,
                   size_t target, const Vec2& u) {
  const Vec2& c = pose.centre;
  const ObstacleState& o = obstacles[target];
  const double foot = (o.position - c).dot(u);
  const double h2 = (o.position - c).squaredNorm() - foot * foot;
  if (foot <= 0.0 || h2 >= o.radius * o.radius) return false;
  const double entry = foot - std::sqrt(o.radius * o.radius - h2);
  if (!(entry < pose.range)) return false;
  const Vec2 p = c + entry * u;
  for (size_t k = 0; k < obstacles.size(); ++k) {
    if (k == target) continue;
    const double s = std::clamp((obstacles[k].position - c).dot(u), 0.0, entry);
    if ((c + s * u - obstacles[k].position).norm() <= obstacles[k].radius) return false;
  }
  for (int y = 0; y < arena.height; ++y)
    for (int x = 0; x < arena.width; ++x) {
      if (!arena.IsBlocked(Cell{x, y})) continue;
      double t0 = 0.0, t1 = entry;
      bool empty = false;
      for (int axis = 0; axis < 2 && !empty; ++axis) {
        const double lo = axis == 0 ? x : y, from = c[axis], d = p[axis] - c[axis];
        if (d == 0.0) {
          empty = !(from >= lo && from <= lo + 1);
          continue;
        }
        double a = (lo - from) / d * entry, b = (lo + 1 - from) / d * entry;
        if (a > b) std::swap(a, b);
        t0 = std::max(t0, a);
        t1 = std::min(t1, b);
      }
      if (!empty && t0 <= t1) return false;
    }
  return true;
}

TEST(ConeSensorTest, AgreesWithDenseRaysOnRandomScenes) {
  std::mt19937_64 rng(28);
  std::uniform_real_distribution<double> coordinate(1, 19), radius(0.3, 1.5), angle(-180, 180), fov(30, 360);
  std::uniform_int_distribution<int> cell(0, 19);
  int seen = 0, hidden = 0, slivers = 0;
  for (int scene = 0; scene < 300; ++scene) {
    ArenaDef arena = SensorArena(20);
    for (int i = 0; i < 25; ++i) BlockCell(&arena, cell(rng), cell(rng));
    const Vec2 centre(cell(rng) + 0.5, cell(rng) + 0.5);
    if (arena.IsBlocked(CellAt(centre))) continue;
    const SensorPose pose = ConePose(centre, angle(rng), fov(rng), 12.0);
    std::vector<ObstacleState> obstacles;
    for (int i = 0; i < 5; ++i) {
      const ObstacleState o = StillDisk(coordinate(rng), coordinate(rng), radius(rng));
      if ((o.position - centre).norm() > o.radius + 0.5) obstacles.push_back(o);
    }
    for (size_t t = 0; t < obstacles.size(); ++t) {
      const Vec2 d = obstacles[t].position - centre;
      const double theta = std::atan2(d.y(), d.x()), alpha = std::asin(obstacles[t].radius / d.norm());
      bool brute = false;
      for (int k = 1; k < 4000 && !brute; ++k) {
        const double phi = theta - alpha + 2 * alpha * k / 4000.0;
        const double off = std::remainder(phi - pose.heading, 2 * 3.141592653589793);
        brute = std::abs(off) <= pose.half_angle &&
                BruteRayClear(pose, arena, obstacles, t, Vec2(std::cos(phi), std::sin(phi)));
      }
      const bool exact = ConeSees(pose, arena, obstacles, t);
      // A clear sample ray proves visibility; the exact test may find a
      // sliver between samples.
      if (brute) ASSERT_TRUE(exact) << "scene " << scene << " obstacle " << t;
      slivers += exact && !brute;
      seen += exact;
      hidden += !exact;
    }
  }
  EXPECT_GT(seen, 100);
  EXPECT_GT(hidden, 100);
  EXPECT_EQ(slivers, 0) << "visible only between 4000 samples";
}

// --- Noise, dropout, latency --------------------------------------------

WorldDef SensorWorld(const std::string& sensor_yaml, const std::string& planners =
                                                          "{A: {type: astar}, B: {type: astar, sensing_radius: 30}}") {
  return LoadWorldFromString("name: s\narena: {width: 40, height: 40}\nrobot: {start: [20, 20], goal: [38, 20], "
                             "sensor: " + sensor_yaml + "}\nobstacles: {count: 0}\nplanners: " + planners + "\n",
                             "inline.yaml");
}

std::vector<ObstacleState> DiskRing(int n, double distance, double phase = 0.0) {
  std::vector<ObstacleState> out;
  for (int i = 0; i < n; ++i) {
    const Vec2 p = Vec2(20.5, 20.5) + distance * UnitAt(phase + 360.0 * i / n);
    out.push_back(ObstacleState{p, Vec2(0.3, -0.2), 0.5});
  }
  return out;
}

std::vector<SensedObstacle> SenseOneTick(const WorldDef& world, size_t planner, int tick,
                                      const std::vector<ObstacleState>& truth) {
  ObstacleSensor sensor(world, world.planners[planner]);
  std::vector<SensedObstacle> out;
  sensor.Sense(RunSeed(world.seed, 3), tick, world.robot.start, truth, &out);
  return out;
}

TEST(SensorNoiseTest, TheDiskSensorWithoutNoiseIsTodaysSensing) {
  const WorldDef world = SensorWorld("{type: disk}");
  const std::vector<ObstacleState> truth = DiskRing(24, 14.8, 3.0);
  const std::vector<SensedObstacle> got = SenseOneTick(world, 0, 0, truth);
  size_t j = 0;
  for (size_t i = 0; i < truth.size(); ++i) {
    if (!((truth[i].position - Vec2(20.5, 20.5)).norm() - truth[i].radius < 15.0)) continue;
    ASSERT_LT(j, got.size());
    EXPECT_EQ(got[j].id, static_cast<int>(i));
    EXPECT_EQ(got[j].position, truth[i].position);
    EXPECT_EQ(got[j].velocity, truth[i].velocity);
    ++j;
  }
  EXPECT_EQ(j, got.size());
  EXPECT_EQ(j, truth.size());
}

TEST(SensorNoiseTest, PlannersOfAPairMeetTheSameDraws) {
  const WorldDef world = SensorWorld("{noise: {position: 0.7, velocity: 0.2}, dropout: 0.3}");
  const std::vector<ObstacleState> truth = DiskRing(40, 12.0);
  int shared = 0;
  for (int tick = 0; tick < 20; ++tick) {
    const std::vector<SensedObstacle> a = SenseOneTick(world, 0, tick, truth), b = SenseOneTick(world, 1, tick, truth);
    // A's range 15 and B's 30 both see the whole ring: the same list.
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].id, b[i].id);
      EXPECT_EQ(a[i].position, b[i].position);
      EXPECT_EQ(a[i].velocity, b[i].velocity);
      EXPECT_NE(a[i].position, truth[static_cast<size_t>(a[i].id)].position);
      ++shared;
    }
    // An obstacle's draw does not depend on the others: alone, it gets the same.
    for (const SensedObstacle& s : a) {
      std::vector<ObstacleState> alone(truth.size(), ObstacleState{Vec2(100, 100), Vec2::Zero(), 0.5});
      alone[static_cast<size_t>(s.id)] = truth[static_cast<size_t>(s.id)];
      const std::vector<SensedObstacle> one = SenseOneTick(world, 0, tick, alone);
      ASSERT_EQ(one.size(), 1u);
      EXPECT_EQ(one[0].position, s.position);
    }
  }
  // About 70 % of 40 x 20 kept.
  EXPECT_GT(shared, 450);
  EXPECT_LT(shared, 650);
}

TEST(SensorNoiseTest, NoiseHasTheGivenStandardDeviation) {
  const WorldDef world = SensorWorld("{noise: {position: 0.5, velocity: 0.1}}");
  const std::vector<ObstacleState> truth = DiskRing(50, 10.0);
  double sum = 0, sum2 = 0, vsum2 = 0;
  int n = 0;
  for (int tick = 0; tick < 200; ++tick)
    for (const SensedObstacle& s : SenseOneTick(world, 0, tick, truth)) {
      const Vec2 e = s.position - truth[static_cast<size_t>(s.id)].position;
      const Vec2 ev = s.velocity - truth[static_cast<size_t>(s.id)].velocity;
      sum += e.x() + e.y();
      sum2 += e.squaredNorm();
      vsum2 += ev.squaredNorm();
      n += 2;
    }
  ASSERT_EQ(n, 2 * 50 * 200);
  EXPECT_NEAR(sum / n, 0.0, 0.02);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.5, 0.02);
  EXPECT_NEAR(std::sqrt(vsum2 / n), 0.1, 0.004);
}

TEST(SensorNoiseTest, DropoutOneSeesNothingAndNoiseZeroIsNoiseFree) {
  const std::vector<ObstacleState> truth = DiskRing(30, 9.0);
  for (int tick = 0; tick < 10; ++tick) EXPECT_TRUE(SenseOneTick(SensorWorld("{dropout: 1}"), 0, tick, truth).empty());
  const std::vector<SensedObstacle> clean = SenseOneTick(SensorWorld("{type: fov, fov: 200}"), 0, 4, truth);
  const std::vector<SensedObstacle> zero =
      SenseOneTick(SensorWorld("{type: fov, fov: 200, noise: {position: 0, velocity: 0}, dropout: 0}"), 0, 4, truth);
  ASSERT_EQ(clean.size(), zero.size());
  EXPECT_GT(clean.size(), 10u);
  EXPECT_LT(clean.size(), 30u);
  for (size_t i = 0; i < clean.size(); ++i) {
    EXPECT_EQ(clean[i].id, zero[i].id);
    EXPECT_EQ(clean[i].position, zero[i].position);
    EXPECT_EQ(clean[i].velocity, zero[i].velocity);
  }
  // With dropout only, the kept obstacles are exact.
  for (const SensedObstacle& s : SenseOneTick(SensorWorld("{dropout: 0.5}"), 0, 4, truth))
    EXPECT_EQ(s.position, truth[static_cast<size_t>(s.id)].position);
}

TEST(SensorLatencyTest, LatencyHandsThePlannerTheReadingOfKTicksBefore) {
  const WorldDef world = SensorWorld("{latency: 3}");
  ObstacleSensor sensor(world, world.planners[0]);
  std::vector<SensedObstacle> out;
  for (int tick = 0; tick < 12; ++tick) {
    // The obstacle stands at x = 22 + tick / 10 at tick.
    const std::vector<ObstacleState> truth = {ObstacleState{Vec2(22 + 0.1 * tick, 25), Vec2(0.1, 0), 0.5}};
    sensor.Sense(1, tick, world.robot.start, truth, &out);
    if (tick < 3) {
      EXPECT_TRUE(out.empty()) << tick;
      continue;
    }
    ASSERT_EQ(out.size(), 1u) << tick;
    EXPECT_EQ(out[0].position.x(), 22 + 0.1 * (tick - 3)) << tick;
    // Sensing a tick again replaces its reading and hands out the same.
    sensor.Sense(1, tick, world.robot.start, truth, &out);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].position.x(), 22 + 0.1 * (tick - 3)) << tick;
  }
}

TEST(SensorHeadingTest, TheConeLooksTowardTheGoalThenAlongTheLastMove) {
  // Goal to the right (+x); fov 90. One obstacle 5 to the left, one 5 to
  // the right of wherever the robot stands.
  const WorldDef world = SensorWorld("{type: fov, fov: 90}");
  ObstacleSensor sensor(world, world.planners[0]);
  std::vector<SensedObstacle> out;
  const auto sense = [&](int tick, Cell cell) {
    const Vec2 c = CellCentre(cell);
    sensor.Sense(1, tick, cell, {StillDisk(c.x() - 5, c.y(), 0.5), StillDisk(c.x() + 5, c.y(), 0.5)}, &out);
    return out.size() == 1 ? out[0].id : -1;
  };
  EXPECT_EQ(sense(0, Cell{20, 20}), 1);   // toward the goal
  EXPECT_EQ(sense(1, Cell{20, 20}), 1);   // a wait keeps the heading
  EXPECT_EQ(sense(2, Cell{19, 20}), 0);   // moved left
  EXPECT_EQ(sense(3, Cell{19, 20}), 0);
  EXPECT_EQ(sense(4, Cell{19, 21}), -1);  // moved up: neither
  EXPECT_EQ(sense(5, Cell{20, 21}), 1);   // moved right
}

// A continuous robot senses from its exact centre and along its own
// heading, not from its cell's centre. Robot at (20.9, 20.5), in cell
// [20, 20] (centre (20.5, 20.5)); range 15: a disk of radius 0.5 centred at
// (36.3, 20.5) is 14.9 from the robot (seen) and 15.3 from the cell's
// centre (not seen).
TEST(SensorHeadingTest, AContinuousRobotSensesFromItsExactPoseAndHeading) {
  const WorldDef world = SensorWorld("{type: disk}");
  ObstacleSensor sensor(world, world.planners[0]);
  std::vector<SensedObstacle> out;
  RobotState robot;
  robot.kinematics.model = RobotModel::kHolonomic;
  robot.cell = Cell{20, 20};
  robot.position = Vec2(20.9, 20.5);
  sensor.Sense(1, 0, robot, {StillDisk(36.3, 20.5, 0.5)}, &out);
  EXPECT_EQ(out.size(), 1u);
  EXPECT_EQ(sensor.pose().centre, robot.position);
  sensor.Sense(1, 1, robot.cell, {StillDisk(36.3, 20.5, 0.5)}, &out);
  EXPECT_TRUE(out.empty());  // from the cell's centre it is out of range

  // A 90-degree cone: a unicycle looks along its heading (up, +y), a
  // holonomic robot toward the goal (+x) before it moves, then along its
  // last velocity, which a stop keeps.
  const WorldDef cone = SensorWorld("{type: fov, fov: 90}");
  const std::vector<ObstacleState> right_and_up = {StillDisk(26, 20.5, 0.5), StillDisk(20.9, 26, 0.5)};
  const auto seen_id = [&](ObstacleSensor& s, int tick, const RobotState& r) {
    s.Sense(1, tick, r, right_and_up, &out);
    return out.size() == 1 ? out[0].id : -1;
  };
  RobotState unicycle = robot;
  unicycle.kinematics.model = RobotModel::kUnicycle;
  unicycle.heading = 1.5707963267948966;
  ObstacleSensor unicycle_sensor(cone, cone.planners[0]);
  EXPECT_EQ(seen_id(unicycle_sensor, 0, unicycle), 1);
  ObstacleSensor holonomic_sensor(cone, cone.planners[0]);
  EXPECT_EQ(seen_id(holonomic_sensor, 0, robot), 0);  // toward the goal
  robot.velocity = Vec2(0, 0.7);
  EXPECT_EQ(seen_id(holonomic_sensor, 1, robot), 1);  // along its velocity
  robot.velocity = Vec2::Zero();
  EXPECT_EQ(seen_id(holonomic_sensor, 2, robot), 1);  // a stop keeps the heading
}

// --- The world file -------------------------------------------------------

TEST(SensorWorldTest, APlannersSensingRadiusOverridesTheRobotsRange) {
  const WorldDef world = SensorWorld("{type: fov, radius: 25, fov: 120, latency: 2}");
  EXPECT_EQ(world.robot.sensor.type, SensorType::kFov);
  EXPECT_EQ(world.planners[0].sensing.sensing_radius, 25.0);  // A gives none
  EXPECT_EQ(world.planners[1].sensing.sensing_radius, 30.0);  // B's own
  EXPECT_EQ(EffectiveSensor(world, world.planners[1]).radius, 30.0);
  EXPECT_EQ(EffectiveSensor(world, world.planners[1]).fov, 120.0);
  EXPECT_EQ(EffectiveSensor(world, world.planners[1]).latency, 2);
  // Without planners the default A and B take the robot's range.
  const WorldDef defaults = LoadWorldFromString("name: d\nrobot: {sensor: {radius: 40}}\n", "inline.yaml");
  for (const PlannerDef& p : defaults.planners) EXPECT_EQ(p.sensing.sensing_radius, 40.0);
  // And with no sensor at all, today's 15.
  const WorldDef plain = LoadWorldFromString("name: p\n", "inline.yaml");
  EXPECT_EQ(plain.robot.sensor.type, SensorType::kDisk);
  for (const PlannerDef& p : plain.planners) EXPECT_EQ(p.sensing.sensing_radius, 15.0);
}

TEST(SensorWorldTest, WorldYamlWritesTheSensorBack) {
  const WorldDef world =
      SensorWorld("{type: fov, radius: 25, fov: 120, noise: {position: 0.25, velocity: 0.125}, dropout: 0.1, "
                  "latency: 2}");
  const std::string text = FormatWorldYaml(world);
  EXPECT_NE(text.find("  sensor:\n    type: fov\n    radius: 25\n    fov: 120\n    noise:\n      position: 0.25\n"
                      "      velocity: 0.125\n    dropout: 0.1\n    latency: 2\n"),
            std::string::npos)
      << text;
  const WorldDef again = LoadWorldFromString(text, "inline.yaml");
  EXPECT_EQ(FirstDifference(world, again).name, "");
  EXPECT_EQ(FormatWorldYaml(again), text);
}

// --- Whole runs ------------------------------------------------------------

TEST(SensorRunTest, EveryPlannerTypeRunsWithANoisyDelayedConeAndReplays) {
  const WorldDef world = LoadWorldFromString(
      "name: noisy\nseed: 3\nmax_ticks: 300\narena: {map: " DYNAV_SOURCE_DIR "/worlds/maps/random-64-64-10.map}\n"
      "robot: {start: [1, 1], goal: [62, 62], sensor: {type: fov, fov: 120, radius: 12, "
      "noise: {position: 2, velocity: 0.5}, dropout: 0.3, latency: 2}}\n"
      "obstacles: {count: 12, radius: 0.9}\n"
      "planners: {A: {type: astar}, B: {type: astar-apf}, C: {type: predictive}, O: {type: oracle}, "
      "P: {type: apf}, R: {type: orca}, S: {type: social-force}}\n",
      "inline.yaml");
  for (const PlannerDef& planner : world.planners)
    for (int run = 0; run < 2; ++run) {
      const RunRecord a = SimulateRun(world, planner, run), b = SimulateRun(world, planner, run);
      EXPECT_GT(a.ticks, 0) << planner.name;
      EXPECT_EQ(a.outcome, b.outcome) << planner.name;
      EXPECT_EQ(a.ticks, b.ticks) << planner.name;
      EXPECT_EQ(a.distance, b.distance) << planner.name;
      EXPECT_EQ(a.min_clearance, b.min_clearance) << planner.name;
    }
}

// The disk sensor given in the file is the sensing of a world without it:
// the same records, run for run.
TEST(SensorRunTest, AnExplicitDiskSensorIsTheDefault) {
  const std::string body = "seed: 11\nobstacles: {count: 8, max_speed: 1.5}\n";
  const WorldDef plain = LoadWorldFromString("name: p\n" + body, "inline.yaml");
  const WorldDef disk = LoadWorldFromString(
      "name: p\nrobot: {sensor: {type: disk, radius: 15, noise: {position: 0, velocity: 0}, dropout: 0, latency: 0}}\n" +
          body,
      "inline.yaml");
  for (size_t p = 0; p < plain.planners.size(); ++p)
    for (int run = 0; run < 5; ++run) {
      const RunRecord a = SimulateRun(plain, plain.planners[p], run), b = SimulateRun(disk, disk.planners[p], run);
      EXPECT_EQ(a.outcome, b.outcome);
      EXPECT_EQ(a.ticks, b.ticks);
      EXPECT_EQ(a.distance, b.distance);
      EXPECT_EQ(a.min_clearance, b.min_clearance);
    }
}

}  // namespace
}  // namespace dynav
