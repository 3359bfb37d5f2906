// The robot as a planner sees it, and the command it gives the robot for one
// tick (paper eqs. 1-2).
#pragma once

#include "dynav/geometry.h"
#include "dynav/kinematics.h"

namespace dynav {

struct RobotState {
  Cell cell;          // the robot sits at this cell's centre (continuous robots: the cell it is in)
  int max_speed = 1;  // v_max, cells per tick along each axis
  double radius = 0.5;
  // Continuous robots (kinematics.continuous()): the exact pose and the
  // last tick's command; the grid robot leaves them as they are.
  KinematicsDef kinematics;      // model and limits
  Vec2 position = Vec2::Zero();  // centre
  Vec2 velocity = Vec2::Zero();  // holonomic: last velocity; unicycle: velocity at the tick's start
  double heading = 0.0;          // unicycle: radians from +x
  double speed = 0.0;            // unicycle: last forward speed, units per tick
  double omega = 0.0;            // unicycle: last turn rate, radians per tick
};

// Where the robot's centre is: its cell's centre for the grid robot.
inline Vec2 RobotCentre(const RobotState& robot) {
  return robot.kinematics.continuous() ? robot.position : CellCentre(robot.cell);
}

// An integer velocity: the robot moves from its cell to cell + (vx, vy) in
// one tick. (0, 0) waits.
//
// A continuous robot reads the continuous part when `continuous` is set
// (Velocity, Twist); a holonomic robot given only (vx, vy) takes it as its
// velocity, a unicycle given no twist ends the run invalid.
struct MoveCommand {
  int vx = 0;
  int vy = 0;
  bool continuous = false;
  double velocity_x = 0.0;  // holonomic: units per tick
  double velocity_y = 0.0;
  double speed = 0.0;       // unicycle: forward speed, units per tick (negative backs up)
  double omega = 0.0;       // unicycle: turn rate, radians per tick (counter-clockwise)

  static MoveCommand Velocity(const Vec2& v) {
    MoveCommand c;
    c.continuous = true;
    c.velocity_x = v.x();
    c.velocity_y = v.y();
    return c;
  }
  static MoveCommand Twist(double speed, double omega) {
    MoveCommand c;
    c.continuous = true;
    c.speed = speed;
    c.omega = omega;
    return c;
  }
};

}  // namespace dynav
