#include "plan/apf_planner.h"

#include <algorithm>
#include <cmath>

namespace dynav {
namespace {

// Smallest surface distance used in the repulsion term, so it stays finite.
constexpr double kMinRho = 0.05;
// cos(45 degrees): half-angle of the cone of "opposite" cells.
constexpr double kOppositeConeCos = 0.70710678118654752;

}  // namespace

bool OnCollisionCourse(const SensedObstacle& o, const Vec2& robot_centre, double influence_radius) {
  const Vec2 d = robot_centre - o.position;
  return d.dot(o.velocity) > 0.0 && d.norm() < influence_radius;
}

void ShapeRepulsion(const PlannerDef& def, const PlanningGrid& grid, const RobotState& robot,
                    const std::vector<const SensedObstacle*>& on_course, CostLayer* cost) {
  const Vec2 robot_centre = CellCentre(robot.cell);
  // Cells of the scope away from the threats are cheaper than the rest of it
  // (Algorithm 2's "opposite direction"). The rest is made dearer rather than
  // the away cells cheaper, so no factor drops below 1 and A*'s heuristic
  // keeps its full strength.
  const float surroundings_factor = static_cast<float>(1.0 / def.opposite_discount);
  const double rho0 = def.repulsion_radius;
  // The unit vectors from each threat to the robot, once per call.
  std::vector<Vec2> away;
  away.reserve(on_course.size());
  for (const SensedObstacle* o : on_course) away.push_back((robot_centre - o->position).normalized());
  // The local scope (paper sec. IV.3): the cells the robot can reach this
  // tick, v_max along each axis, clipped to the grid.
  const int v = robot.max_speed;
  const int x0 = std::max(0, robot.cell.x - v), x1 = std::min(grid.width() - 1, robot.cell.x + v);
  const int y0 = std::max(0, robot.cell.y - v), y1 = std::min(grid.height() - 1, robot.cell.y + v);
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const int index = grid.Index(Cell{x, y});
      if (grid.IsBlocked(index)) continue;
      const Vec2 c = CellCentre(Cell{x, y});
      const Vec2 offset = c - robot_centre;
      bool in_away_cone = false;
      if (offset.x() != 0.0 || offset.y() != 0.0) {
        const double edge = kOppositeConeCos * offset.norm();
        for (const Vec2& a : away) in_away_cone = in_away_cone || offset.dot(a) >= edge;
      }
      bool shaded = !in_away_cone;
      float factor = shaded ? surroundings_factor : 1.0f;
      // Repulsion near each threat, added on top.
      for (const SensedObstacle* o : on_course) {
        const double rho = std::max(kMinRho, (c - o->position).norm() - o->radius);
        if (rho >= rho0) continue;
        const double term = 1.0 / rho - 1.0 / rho0;
        factor = static_cast<float>(factor + def.repulsion_gain * term * term);
        shaded = true;
      }
      if (shaded) cost->SetFactor(index, factor);
    }
  }
}

PlanOutput ApfPlanner::Plan(const PlanningGrid& grid, const RobotState& robot,
                            const std::vector<SensedObstacle>& obstacles, Cell goal,
                            CostLayer* cost) {
  cost->Reset();
  const Vec2 robot_centre = CellCentre(robot.cell);
  std::vector<const SensedObstacle*> on_course;
  for (const SensedObstacle& o : obstacles)
    if (OnCollisionCourse(o, robot_centre, def_.influence_radius)) on_course.push_back(&o);
  if (!on_course.empty()) ShapeRepulsion(def_, grid, robot, on_course, cost);

  PlanOutput out = SearchAndMove(grid, robot, goal, cost);
  out.repulsion_active = !on_course.empty();
  for (const SensedObstacle* o : on_course) out.collision_course_ids.push_back(o->id);
  return out;
}

}  // namespace dynav
