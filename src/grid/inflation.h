// The robot's configuration space on the planning grid: static cells and the
// arena border grown by the robot's radius, as nav2's inflation layer does.
#pragma once

#include "dynav/planning_grid.h"

namespace dynav {

// Marks as kInflated every free cell whose centre lies closer than
// robot_radius to a static cell or to the border (touching is not
// overlapping, so a robot of radius 0.5 or less inflates nothing). Call
// after PlanningGrid::ResetToStatic; the marks last until the next reset.
void InflateStatic(double robot_radius, PlanningGrid* grid);

}  // namespace dynav
