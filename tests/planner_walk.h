// A planner walked on a fixed grid without obstacles, for the local methods'
// tests (apf, orca, social-force): the wall across the way that makes a
// field's local minimum, and the walk that moves the robot by each command.
#pragma once

#include <gtest/gtest.h>

#include "dynav/planner.h"

namespace dynav::testing {

// 40 x 21 cells, a static wall at x = 20 from y = 3 to 17; robot (10, 10),
// goal (30, 10) on either side of it.
inline PlanningGrid WallAcrossTheWay() {
  PlanningGrid grid(40, 21);
  for (int y = 3; y <= 17; ++y) grid.Set(Cell{20, y}, CellState::kStatic);
  return grid;
}

// Where the robot stands after at most max_ticks commands of planner, or on
// reaching goal; a move onto a blocked cell is a failure of the test.
inline Cell WalkOnGrid(Planner& planner, const PlanningGrid& grid, RobotState robot, Cell goal, int max_ticks) {
  CostLayer cost(grid.size());
  for (int tick = 0; tick < max_ticks && robot.cell != goal; ++tick) {
    const MoveCommand c = planner.Plan(grid, robot, {}, goal, &cost).command;
    robot.cell = Cell{robot.cell.x + c.vx, robot.cell.y + c.vy};
    if (!grid.Contains(robot.cell) || grid.IsBlocked(robot.cell)) {
      ADD_FAILURE() << "tick " << tick << " moved onto a blocked cell";
      break;
    }
  }
  return robot.cell;
}

}  // namespace dynav::testing
