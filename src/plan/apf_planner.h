// Algorithm B of the paper: algorithm A plus an artificial potential field
// that switches on only for obstacles on a collision course (paper sec. IV).
#pragma once

#include "plan/astar_planner.h"

namespace dynav {

class ApfPlanner : public AstarPlanner {
 public:
  explicit ApfPlanner(const PlannerDef& def) : AstarPlanner(def) {}
  PlanOutput Plan(const PlanningGrid& grid, const RobotState& robot,
                  const std::vector<SensedObstacle>& obstacles, Cell goal,
                  CostLayer* cost) override;
};

// Whether obstacle o is on a collision course with a robot at robot_centre:
// it moves towards the robot (d . v > 0 with d = robot - obstacle) and is
// closer than influence_radius.
bool OnCollisionCourse(const SensedObstacle& o, const Vec2& robot_centre, double influence_radius);

// Shapes cost for the obstacles on a collision course, in the robot's local
// scope only (the cells it can reach this tick, v_max along each axis: the
// paper's green shading "in the MR's local scope", sec. VII). There, cells
// outside every obstacle's "away" cone (90 degrees, pointing from the
// obstacle through the robot) cost 1 / opposite_discount, so the away cells
// are relatively cheaper, and cells within repulsion_radius of an obstacle's
// surface gain repulsion_gain (1/rho - 1/rho0)^2.
void ShapeRepulsion(const PlannerDef& def, const PlanningGrid& grid, const RobotState& robot,
                    const std::vector<const SensedObstacle*>& on_course, CostLayer* cost);

}  // namespace dynav
