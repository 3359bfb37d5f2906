#include "sim/sensor.h"

#include <algorithm>
#include <cmath>

#include "base/random.h"
#include "collision/ray_cast.h"
#include "collision/swept_circle.h"

namespace dynav {
namespace {

constexpr double kPi = 3.141592653589793;

double AngleOf(const Vec2& v) { return std::atan2(v.y(), v.x()); }

// The points where the circles (a, ra) and (b, rb) cross (none, or two that
// may coincide).
void CircleCrossings(const Vec2& a, double ra, const Vec2& b, double rb, std::vector<Vec2>* out) {
  const Vec2 ab = b - a;
  const double d = ab.norm();
  if (d == 0.0 || d > ra + rb || d < std::abs(ra - rb)) return;
  const double x = (d * d + ra * ra - rb * rb) / (2.0 * d);
  const double h = std::sqrt(std::max(0.0, ra * ra - x * x));
  const Vec2 e = ab / d, n(-e.y(), e.x());
  out->push_back(a + x * e + h * n);
  out->push_back(a + x * e - h * n);
}

// The points where the circle (centre, r) crosses the segment p q.
void SegmentCrossings(const Vec2& p, const Vec2& q, const Vec2& centre, double r, std::vector<Vec2>* out) {
  const Vec2 d = q - p, f = p - centre;
  const double a = d.squaredNorm(), b = f.dot(d), c = f.squaredNorm() - r * r;
  const double disc = b * b - a * c;
  if (a == 0.0 || disc < 0.0) return;
  for (const double s : {(-b - std::sqrt(disc)) / a, (-b + std::sqrt(disc)) / a})
    if (s >= 0.0 && s <= 1.0) out->push_back(p + s * d);
}

// The cells of arena that meet the box [lo, hi], clamped to the arena.
template <typename Visit>
void ForBlockedCells(const ArenaDef& arena, const Vec2& lo, const Vec2& hi, Visit visit) {
  if (arena.blocked.empty()) return;
  const int x0 = std::clamp(static_cast<int>(std::floor(lo.x())), 0, arena.width - 1);
  const int x1 = std::clamp(static_cast<int>(std::floor(hi.x())), 0, arena.width - 1);
  const int y0 = std::clamp(static_cast<int>(std::floor(lo.y())), 0, arena.height - 1);
  const int y1 = std::clamp(static_cast<int>(std::floor(hi.y())), 0, arena.height - 1);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      if (arena.IsBlocked(Cell{x, y})) visit(x, y);
}

// Whether the segment from the pose's centre to p touches a blocked cell or
// one of the occluders' disks (closed shapes: grazing blocks).
bool SegmentBlocked(const Vec2& c, const Vec2& p, const ArenaDef& arena, const std::vector<ObstacleState>& obstacles,
                    const std::vector<size_t>& occluders) {
  for (const size_t k : occluders)
    if (SweepCircles(c, p, obstacles[k].position, obstacles[k].position, obstacles[k].radius).min_distance <=
        obstacles[k].radius)
      return true;
  const double length = (p - c).norm();
  if (length == 0.0) return false;
  const Vec2 u = (p - c) / length;
  bool blocked = false;
  ForBlockedCells(arena, c.cwiseMin(p), c.cwiseMax(p), [&](int x, int y) {
    blocked = blocked || RayBoxEntry(c, u, length, Vec2(x, y), Vec2(x + 1, y + 1)).hit;
  });
  return blocked;
}

}  // namespace

SensorDef EffectiveSensor(const WorldDef& world, const PlannerDef& planner) {
  SensorDef sensor = world.robot.sensor;
  sensor.radius = planner.sensing.sensing_radius;
  return sensor;
}

bool InDiskRange(const SensorPose& pose, const ObstacleState& o) {
  return (o.position - pose.centre).norm() - o.radius < pose.range;
}

bool ConeSees(const SensorPose& pose, const ArenaDef& arena, const std::vector<ObstacleState>& obstacles,
              size_t target) {
  const ObstacleState& o = obstacles[target];
  const Vec2& c = pose.centre;
  if (!InDiskRange(pose, o)) return false;  // no point of the disk is in range
  const double dist = (o.position - c).norm();
  if (dist <= o.radius) return true;  // the centre lies in the disk
  // Directions as angles phi relative to the target's centre direction;
  // the rays through the open disk are phi in (-alpha, alpha).
  const double theta0 = AngleOf(o.position - c);
  const double alpha = std::asin(o.radius / dist);
  // The open fan (-alpha, alpha) must meet the closed cone.
  if (pose.half_angle < kPi && !(std::abs(WrapAngle(theta0 - pose.heading)) < pose.half_angle + alpha)) return false;
  std::vector<double> critical = {0.0};
  const auto add_angle = [&](double theta) {
    const double phi = WrapAngle(theta - theta0);
    if (-alpha < phi && phi < alpha) critical.push_back(phi);
  };
  std::vector<Vec2> points;
  // Where the verdict may change: the cone's edges; where the disk's
  // boundary crosses the range circle, another disk's or a blocked cell's
  // edge; another disk's tangents; a blocked cell's corners.
  if (pose.half_angle < kPi) {
    add_angle(pose.heading - pose.half_angle);
    add_angle(pose.heading + pose.half_angle);
  }
  CircleCrossings(c, pose.range, o.position, o.radius, &points);
  // Every entry point lies closer than dist: a disk farther than that
  // touches no segment to one.
  std::vector<size_t> occluders;
  for (size_t k = 0; k < obstacles.size(); ++k) {
    if (k == target) continue;
    const ObstacleState& other = obstacles[k];
    const double d = (other.position - c).norm();
    if (d - other.radius > dist) continue;
    occluders.push_back(k);
    if (d > other.radius) {
      const double theta = AngleOf(other.position - c), half = std::asin(other.radius / d);
      add_angle(theta - half);
      add_angle(theta + half);
    }
    CircleCrossings(other.position, other.radius, o.position, o.radius, &points);
  }
  const Vec2 reach(o.radius, o.radius);
  ForBlockedCells(arena, c.cwiseMin(o.position - reach), c.cwiseMax(o.position + reach), [&](int x, int y) {
    const Vec2 corners[4] = {Vec2(x, y), Vec2(x + 1, y), Vec2(x + 1, y + 1), Vec2(x, y + 1)};
    for (int i = 0; i < 4; ++i) {
      points.push_back(corners[i]);
      SegmentCrossings(corners[i], corners[(i + 1) % 4], o.position, o.radius, &points);
    }
  });
  for (const Vec2& p : points)
    if (p != c) add_angle(AngleOf(p - c));
  std::sort(critical.begin(), critical.end());
  // One ray at each critical direction and one between each two.
  std::vector<double> rays;
  double previous = -alpha;
  for (const double phi : critical) {
    rays.push_back(0.5 * (previous + phi));
    rays.push_back(phi);
    previous = phi;
  }
  rays.push_back(0.5 * (previous + alpha));
  for (const double phi : rays) {
    const double theta = theta0 + phi;
    if (std::abs(WrapAngle(theta - pose.heading)) > pose.half_angle) continue;
    const Vec2 u(std::cos(theta), std::sin(theta));
    const RayEntry entry = RayDiskEntry(c, u, o.position, o.radius);
    if (!entry.hit) continue;
    // The centre ray's entry is the disk's nearest point, in range above.
    if (phi != 0.0 && !(entry.distance < pose.range)) continue;
    if (!SegmentBlocked(c, c + entry.distance * u, arena, obstacles, occluders)) return true;
  }
  return false;
}

void SeeObstacles(const SensorDef& sensor, const SensorPose& pose, const ArenaDef& arena,
                  const std::vector<ObstacleState>& obstacles, std::vector<SensedObstacle>* seen) {
  seen->clear();
  for (size_t i = 0; i < obstacles.size(); ++i) {
    const ObstacleState& o = obstacles[i];
    const bool sees = sensor.type == SensorType::kDisk ? InDiskRange(pose, o) : ConeSees(pose, arena, obstacles, i);
    if (sees) seen->push_back(SensedObstacle{static_cast<int>(i), o.position, o.velocity, o.radius});
  }
}

void CorruptReading(const SensorDef& sensor, std::uint64_t run_seed, int tick, std::vector<SensedObstacle>* seen) {
  if (sensor.dropout <= 0.0 && sensor.noise_position <= 0.0 && sensor.noise_velocity <= 0.0) return;
  size_t kept = 0;
  for (const SensedObstacle& s : *seen) {
    // Always the same draws in the same order: dropout, then position,
    // then velocity, so one key never shifts another's numbers.
    Random random(CounterSeed(run_seed, static_cast<std::uint64_t>(tick), static_cast<std::uint64_t>(s.id)));
    const double u = random.Uniform();
    double px, py, vx, vy;
    random.Gaussians(&px, &py);
    random.Gaussians(&vx, &vy);
    if (u < sensor.dropout) continue;
    SensedObstacle noisy = s;
    if (sensor.noise_position > 0.0) noisy.position += sensor.noise_position * Vec2(px, py);
    if (sensor.noise_velocity > 0.0) noisy.velocity += sensor.noise_velocity * Vec2(vx, vy);
    (*seen)[kept++] = noisy;
  }
  seen->resize(kept);
}

namespace {

// How far a lidar's estimate may move in a tick and still be the same
// obstacle: the fastest an obstacle of the world moves, plus a unit for the
// estimate's own error.
double TrackGate(const WorldDef& world) {
  double speed = world.obstacles.has_list ? 0.0 : world.obstacles.max_speed;
  for (const ObstacleSpec& o : world.obstacles.list) speed = std::max(speed, o.velocity.norm());
  return speed + 1.0;
}

// The largest obstacle the world may hold (the lidar's clustering allows
// for its grazing returns).
double LargestObstacle(const WorldDef& world) {
  double radius = world.obstacles.has_list ? 0.0 : world.obstacles.radius;
  for (const ObstacleSpec& o : world.obstacles.list) radius = std::max(radius, o.radius);
  return radius;
}

}  // namespace

ObstacleSensor::ObstacleSensor(const WorldDef& world, const PlannerDef& planner)
    : world_(world), sensor_(EffectiveSensor(world, planner)), tracker_(TrackGate(world)) {}

void ObstacleSensor::Read(std::uint64_t run_seed, int tick, const std::vector<ObstacleState>& truth,
                          Reading* reading) {
  reading->tick = tick;
  reading->ranges.clear();
  if (sensor_.type == SensorType::kLidar) {
    CastLidar(pose_, sensor_.beams, world_.arena, truth, &scan_);
    EstimateDisks(pose_, scan_, LargestObstacle(world_), &disks_);
    tracker_.Update(tick, disks_, &reading->obstacles);
    reading->ranges = scan_.ranges;
  } else {
    SeeObstacles(sensor_, pose_, world_.arena, truth, &reading->obstacles);
  }
  CorruptReading(sensor_, run_seed, tick, &reading->obstacles);
}

void ObstacleSensor::Sense(std::uint64_t run_seed, int tick, Cell robot_cell, const std::vector<ObstacleState>& truth,
                           std::vector<SensedObstacle>* sensed) {
  // The heading: the last move's direction (a wait keeps it), toward the
  // goal before the first move.
  if (!started_) {
    heading_ = AngleOf(CellCentre(world_.robot.goal) - CellCentre(robot_cell));
    started_ = true;
  } else if (robot_cell != last_cell_) {
    heading_ = AngleOf(Vec2(robot_cell.x - last_cell_.x, robot_cell.y - last_cell_.y));
  }
  last_cell_ = robot_cell;
  SenseFrom(run_seed, tick, CellCentre(robot_cell), truth, sensed);
}

void ObstacleSensor::Sense(std::uint64_t run_seed, int tick, const RobotState& robot,
                           const std::vector<ObstacleState>& truth, std::vector<SensedObstacle>* sensed) {
  if (!robot.kinematics.continuous()) {
    Sense(run_seed, tick, robot.cell, truth, sensed);
    return;
  }
  if (robot.kinematics.model == RobotModel::kUnicycle) {
    heading_ = robot.heading;
  } else if (!started_) {
    heading_ = AngleOf(CellCentre(world_.robot.goal) - robot.position);
  } else if (robot.velocity != Vec2::Zero()) {
    heading_ = AngleOf(robot.velocity);
  }
  started_ = true;
  SenseFrom(run_seed, tick, robot.position, truth, sensed);
}

void ObstacleSensor::SenseFrom(std::uint64_t run_seed, int tick, const Vec2& centre,
                               const std::vector<ObstacleState>& truth, std::vector<SensedObstacle>* sensed) {
  pose_.centre = centre;
  pose_.heading = heading_;
  pose_.half_angle = sensor_.type == SensorType::kDisk ? kPi : sensor_.fov * kPi / 360.0;
  pose_.range = sensor_.radius;
  while (!readings_.empty() && readings_.back().tick >= tick) readings_.pop_back();
  readings_.emplace_back();
  Read(run_seed, tick, truth, &readings_.back());
  while (readings_.size() > 1 && readings_[1].tick <= tick - sensor_.latency) readings_.pop_front();
  sensed->clear();
  delayed_ranges_.clear();
  if (readings_.front().tick <= tick - sensor_.latency) {
    *sensed = readings_.front().obstacles;
    delayed_ranges_ = readings_.front().ranges;
  }
}

}  // namespace dynav
