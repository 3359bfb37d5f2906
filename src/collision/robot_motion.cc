#include "collision/robot_motion.h"

#include <algorithm>
#include <cmath>

#include "base/number_format.h"

namespace dynav {
namespace {

constexpr double kMotionPi = 3.141592653589793;

// Whether value is within limit, allowing a planner's rounding.
bool KeepsLimit(double value, double limit) { return std::isfinite(value) && value <= limit * (1 + 1e-9) + 1e-12; }

std::string LimitExceeded(const char* what, double value, const char* limit_name, double limit) {
  return std::string(what) + " " + FormatShortest(value) + " above " + limit_name + " " + FormatShortest(limit);
}

// A holonomic robot given an integer move takes it as its velocity.
Vec2 HolonomicVelocity(const MoveCommand& c) {
  return c.continuous ? Vec2(c.velocity_x, c.velocity_y) : Vec2(c.vx, c.vy);
}

}  // namespace

std::string ContinuousCommandProblem(const RobotState& robot, const MoveCommand& command) {
  const KinematicsDef& k = robot.kinematics;
  if (k.model == RobotModel::kHolonomic) {
    const Vec2 u = HolonomicVelocity(command);
    if (!KeepsLimit(u.norm(), k.max_speed)) return LimitExceeded("speed", u.norm(), "max_speed", k.max_speed);
    const double change = (u - robot.velocity).norm();
    if (!KeepsLimit(change, k.max_accel)) return LimitExceeded("velocity change", change, "max_accel", k.max_accel);
    return "";
  }
  if (!command.continuous) return "an integer move, not a (speed, omega) twist, for a unicycle";
  if (!KeepsLimit(std::abs(command.speed), k.max_speed))
    return LimitExceeded("speed", std::abs(command.speed), "max_speed", k.max_speed);
  if (!KeepsLimit(std::abs(command.omega), k.max_omega))
    return LimitExceeded("turn rate", std::abs(command.omega), "max_omega", k.max_omega);
  if (!KeepsLimit(std::abs(command.speed - robot.speed), k.max_accel))
    return LimitExceeded("speed change", std::abs(command.speed - robot.speed), "max_accel", k.max_accel);
  if (!KeepsLimit(std::abs(command.omega - robot.omega), k.max_alpha))
    return LimitExceeded("turn rate change", std::abs(command.omega - robot.omega), "max_alpha", k.max_alpha);
  return "";
}

MoveCommand ReachableCommand(const RobotState& robot, const MoveCommand& wanted) {
  const KinematicsDef& k = robot.kinematics;
  if (k.model == RobotModel::kGrid) {
    MoveCommand c;
    c.vx = std::clamp(wanted.vx, -robot.max_speed, robot.max_speed);
    c.vy = std::clamp(wanted.vy, -robot.max_speed, robot.max_speed);
    return c;
  }
  if (k.model == RobotModel::kHolonomic) {
    Vec2 desired = HolonomicVelocity(wanted);
    if (desired.norm() > k.max_speed) desired *= k.max_speed / desired.norm();
    Vec2 change = desired - robot.velocity;
    if (change.norm() > k.max_accel) change *= k.max_accel / change.norm();
    Vec2 u = robot.velocity + change;
    if (u.norm() > k.max_speed) u *= k.max_speed / u.norm();  // rounding only
    return MoveCommand::Velocity(u);
  }
  const double speed = std::clamp(wanted.speed, robot.speed - k.max_accel, robot.speed + k.max_accel);
  const double omega = std::clamp(wanted.omega, robot.omega - k.max_alpha, robot.omega + k.max_alpha);
  return MoveCommand::Twist(std::clamp(speed, -k.max_speed, k.max_speed), std::clamp(omega, -k.max_omega, k.max_omega));
}

Arc ContinuousPath(const RobotState& robot, const MoveCommand& command) {
  if (robot.kinematics.model == RobotModel::kHolonomic) {
    const Vec2 u = HolonomicVelocity(command);
    // A straight arc along u; a standing robot keeps heading 0.
    const double heading = u.squaredNorm() > 0.0 ? std::atan2(u.y(), u.x()) : 0.0;
    return Arc{robot.position, heading, u.norm(), 0.0};
  }
  // A unicycle's limit max_omega <= pi keeps the clamp a no-op.
  return Arc{robot.position, robot.heading, command.speed, std::clamp(command.omega, -kMotionPi, kMotionPi)};
}

void FinishContinuousMove(const Arc& path, const MoveCommand& command, RobotState* robot) {
  robot->position = path.At(1.0);
  robot->cell = CellAt(robot->position);
  if (robot->kinematics.model == RobotModel::kHolonomic) {
    robot->velocity = HolonomicVelocity(command);
    return;
  }
  robot->heading = WrapAngle(path.HeadingAt(1.0));
  robot->speed = command.speed;
  robot->omega = command.omega;
  robot->velocity = path.VelocityAt(1.0);
}

}  // namespace dynav
