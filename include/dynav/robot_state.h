// The robot as a planner sees it, and the command it gives the robot for one
// tick (paper eqs. 1-2).
#pragma once

#include "dynav/geometry.h"

namespace dynav {

struct RobotState {
  Cell cell;          // the robot sits at this cell's centre
  int max_speed = 1;  // v_max, cells per tick along each axis
  double radius = 0.5;
};

// An integer velocity: the robot moves from its cell to cell + (vx, vy) in
// one tick. (0, 0) waits.
struct MoveCommand {
  int vx = 0;
  int vy = 0;
};

}  // namespace dynav
