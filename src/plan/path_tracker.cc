#include "plan/path_tracker.h"

#include <algorithm>
#include <cmath>

#include "collision/robot_motion.h"

namespace dynav {
namespace {

constexpr double kTrackPi = 3.141592653589793;

// The holonomic command: the velocity moved towards desired within the
// limits (ReachableCommand).
MoveCommand LimitedVelocity(const RobotState& robot, const Vec2& desired) {
  return ReachableCommand(robot, MoveCommand::Velocity(desired));
}

// Pure pursuit (Coulter 1992) towards target: the arc through the robot's
// pose and target has curvature 2 sin(alpha) / l, alpha the target's
// bearing and l its distance. A target behind the robot turns it in place.
MoveCommand PursueTwist(const RobotState& robot, const Vec2& target) {
  const KinematicsDef& k = robot.kinematics;
  const Vec2 to = target - robot.position;
  const double l = to.norm();
  if (l < 1e-9) return LimitedTwist(robot, 0.0, 0.0);
  const double alpha = WrapAngle(std::atan2(to.y(), to.x()) - robot.heading);
  if (std::abs(alpha) > kTrackPi / 2) return LimitedTwist(robot, 0.0, std::copysign(k.max_omega, alpha));
  const double curvature = 2.0 * std::sin(alpha) / l;
  double speed = std::min(k.max_speed, l);
  double omega = speed * curvature;
  if (std::abs(omega) > k.max_omega) {
    // Keep the arc, slow down: the turn rate is the tighter limit.
    speed = k.max_omega / std::abs(curvature);
    omega = std::copysign(k.max_omega, curvature);
  }
  return LimitedTwist(robot, speed, omega);
}

}  // namespace

double TrackingLookahead(const RobotState& robot) {
  return std::max(2.0, 2.0 * robot.kinematics.max_speed);
}

Vec2 LookaheadPoint(const RobotState& robot, const std::vector<Cell>& path, double lookahead) {
  Vec2 from = robot.position;
  double left = lookahead;
  for (size_t i = 1; i < path.size(); ++i) {
    const Vec2 to = CellCentre(path[i]);
    const double length = (to - from).norm();
    if (length >= left) return from + (to - from) * (left / length);
    left -= length;
    from = to;
  }
  return from;
}

double StoppingSpeed(double gap, double max_accel) {
  if (gap <= 0.0) return 0.0;
  // From v braking by a: v + (v - a) + ... <= v^2 / (2a) + v / 2 + a / 8
  // (the last partial step at most a / 8 over the continuous sum), which
  // is (v + a / 2)^2 / (2a).
  const double a = max_accel;
  return std::max(0.0, std::sqrt(2.0 * a * gap) - 0.5 * a);
}

Vec2 BorderSpeedCap(const PlanningGrid& grid, const RobotState& robot, const Vec2& desired) {
  const Vec2 p = robot.position;
  const double r = robot.radius, a = robot.kinematics.max_accel;
  Vec2 v = desired;
  // A little short of touching, so that rounding never makes it an overlap.
  constexpr double kSlack = 1e-6;
  if (v.x() > 0) v.x() = std::min(v.x(), StoppingSpeed(grid.width() - r - kSlack - p.x(), a));
  if (v.x() < 0) v.x() = std::max(v.x(), -StoppingSpeed(p.x() - r - kSlack, a));
  if (v.y() > 0) v.y() = std::min(v.y(), StoppingSpeed(grid.height() - r - kSlack - p.y(), a));
  if (v.y() < 0) v.y() = std::max(v.y(), -StoppingSpeed(p.y() - r - kSlack, a));
  return v;
}

bool StopsShortOfTheBorder(const PlanningGrid& grid, RobotState robot, MoveCommand command) {
  const auto no_cell = [](int, int) { return false; };
  // Each tick slows by max_accel, so the stop takes at most
  // max_speed / max_accel + 1 ticks; the loop's bound only guards
  // against a limit of zero.
  for (int tick = 0; tick < 1000; ++tick) {
    const Arc arc = ContinuousPath(robot, command);
    if (SweepArcStatic(arc, robot.radius, grid.width(), grid.height(), no_cell).hit) return false;
    FinishContinuousMove(arc, command, &robot);
    if (command.speed == 0.0) return true;
    command = LimitedTwist(robot, 0.0, 0.0);
  }
  return false;
}

// The holonomic command towards desired that keeps the border caps
// whenever max_accel allows: braking into the caps' box comes first (the
// box's nearest point to the velocity), then the rest of the change goes
// towards desired. A per-axis cap alone can fall short, as max_accel bounds
// the norm of the change of both axes together.
MoveCommand CappedVelocity(const PlanningGrid& grid, const RobotState& robot, const Vec2& desired) {
  const double a = robot.kinematics.max_accel;
  const Vec2 v = robot.velocity;
  const Vec2 inside = BorderSpeedCap(grid, robot, v);  // the box's point nearest v (the box holds 0)
  const Vec2 brake = inside - v;
  if (brake.norm() >= a) return MoveCommand::Velocity(v + brake * (a / brake.norm()));
  // From inside towards the capped desired velocity as far as |u - v| <= a
  // lets: the largest s in [0, 1] with |brake + s e| <= a.
  Vec2 d = BorderSpeedCap(grid, robot, desired);
  if (d.norm() > robot.kinematics.max_speed) d *= robot.kinematics.max_speed / d.norm();
  const Vec2 e = d - inside;
  const double ee = e.squaredNorm();
  double s = 1.0;
  if (ee > 0.0 && (brake + e).norm() > a) {
    const double be = brake.dot(e), c = brake.squaredNorm() - a * a;  // c < 0
    s = std::clamp((-be + std::sqrt(std::max(0.0, be * be - ee * c))) / ee, 0.0, 1.0);
  }
  Vec2 u = inside + s * e;
  // Rounding: never beyond the limits the simulator checks.
  if ((u - v).norm() > a) u = v + (u - v) * (a / (u - v).norm());
  if (u.norm() > robot.kinematics.max_speed) u *= robot.kinematics.max_speed / u.norm();
  return MoveCommand::Velocity(u);
}

MoveCommand TrackPath(const PlanningGrid& grid, const RobotState& robot, const std::vector<Cell>& path) {
  const bool holonomic = robot.kinematics.model == RobotModel::kHolonomic;
  if (path.size() < 2) return holonomic ? LimitedVelocity(robot, Vec2::Zero()) : LimitedTwist(robot, 0.0, 0.0);
  const Vec2 target = LookaheadPoint(robot, path, TrackingLookahead(robot));
  if (holonomic) return CappedVelocity(grid, robot, target - robot.position);
  // Pure pursuit, as fast as stopping short of the border afterwards
  // allows; a state from which braking was safe keeps it safe, since
  // braking on (the fallback) is the tail of the stop checked a tick ago.
  const MoveCommand pursuit = PursueTwist(robot, target);
  if (StopsShortOfTheBorder(grid, robot, pursuit)) return pursuit;
  const MoveCommand brake = LimitedTwist(robot, 0.0, 0.0);
  const MoveCommand slowest = LimitedTwist(robot, 0.0, pursuit.omega);
  if (!StopsShortOfTheBorder(grid, robot, slowest)) return brake;
  // The fastest safe speed on the pursuit's turn rate, to within 1e-3 of
  // the speed range (safety is not monotone in the speed everywhere, but
  // the lower end is safe and the search keeps a safe end).
  double safe = slowest.speed, unsafe = pursuit.speed;
  while (unsafe - safe > 1e-3 * robot.kinematics.max_speed) {
    const double mid = 0.5 * (safe + unsafe);
    if (StopsShortOfTheBorder(grid, robot, LimitedTwist(robot, mid, pursuit.omega)))
      safe = mid;
    else
      unsafe = mid;
  }
  return LimitedTwist(robot, safe, pursuit.omega);
}

MoveCommand CommandToward(const RobotState& robot, const Vec2& velocity) {
  if (robot.kinematics.model == RobotModel::kHolonomic) return LimitedVelocity(robot, velocity);
  const double speed = velocity.norm();
  if (speed < 1e-12) return LimitedTwist(robot, 0.0, 0.0);
  const double error = WrapAngle(std::atan2(velocity.y(), velocity.x()) - robot.heading);
  return LimitedTwist(robot, speed * std::max(0.0, std::cos(error)), error);
}

MoveCommand LimitedTwist(const RobotState& robot, double speed, double omega) {
  return ReachableCommand(robot, MoveCommand::Twist(speed, omega));
}

}  // namespace dynav
