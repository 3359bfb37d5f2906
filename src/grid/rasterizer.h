// Projects sensed obstacles into the planning grid (SPEC section 2, step 2).
#pragma once

#include <vector>

#include "dynav/sensed_obstacle.h"
#include "dynav/planning_grid.h"

namespace dynav {

// Marks as kObstacle every free cell whose centre lies closer than
// obstacle.radius + extra_radius to a sensed obstacle's centre. Call after
// PlanningGrid::ResetToStatic or ClearObstacles, so nothing marked in an
// earlier tick remains.
void RasterizeObstacles(const std::vector<SensedObstacle>& obstacles, double extra_radius,
                        PlanningGrid* grid);

}  // namespace dynav
