// Algorithm B of the paper: algorithm A plus an artificial potential field
// that switches on only for obstacles on a collision course (paper sec. IV).
#pragma once

#include <functional>
#include <vector>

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

// The unit vectors from each threat's centre to the robot's.
std::vector<Vec2> AwayFromThreats(const Vec2& robot_centre, const std::vector<const SensedObstacle*>& on_course);

// Shapes cost for the obstacles on a collision course (docs/MODEL.md,
// "Algorithm B"), over the local scope (the cells the robot can reach this
// tick: the paper's green shading "in the MR's local scope", sec. VII) or,
// with shade: disk, the influence disk and the threats' repulsion disks.
// There, cells inside an away cone (90 degrees around each of away) cost
// opposite_discount times the rest: with opposite_cost: raise the rest cost
// 1 / opposite_discount, with lower the away cells cost opposite_discount;
// and cells within repulsion_radius of an obstacle's surface gain
// repulsion_gain (1/rho - 1/rho0)^2.
void ShapeRepulsion(const PlannerDef& def, const PlanningGrid& grid, const RobotState& robot,
                    const std::vector<const SensedObstacle*>& on_course, const std::vector<Vec2>& away,
                    CostLayer* cost);

// repulsion: force. The field the robot follows: the unit pull towards the
// goal plus, for each threat whose surface is closer than repulsion_radius,
// repulsion_gain (1/rho - 1/rho0) along the threat-to-robot direction.
Vec2 RepulsionForce(const PlannerDef& def, const Vec2& robot_centre, Cell goal,
                    const std::vector<const SensedObstacle*>& on_course);

// The move to the reachable cell (Chebyshev distance <= max_speed, free, a
// straight move free of blocked cells) of least score; of equal scores the
// farther cell; (0, 0) only when no cell around the robot is free. With
// eight_only, only the 8 cells max_speed away along an axis or a diagonal.
MoveCommand BestReachableMove(const PlanningGrid& grid, const RobotState& robot,
                              const std::function<double(Cell)>& score, bool eight_only = false);

// type: astar-apf and B's keys (docs/WORLD_FORMAT.md).
PlannerRegistration ApfRegistration();

}  // namespace dynav
