#include "plan/apf_planner.h"

#include <algorithm>
#include <cmath>

namespace dynav {
namespace {

// Smallest surface distance used in the repulsion term, so it stays finite.
constexpr double kMinRho = 0.05;
// cos(45 degrees): half-angle of the cone of "opposite" cells.
constexpr double kOppositeConeCos = 0.70710678118654752;

// The robot's local scope (paper sec. IV.3): the cells it can reach in one
// tick, v_max cells along each axis, clipped to the grid.
struct Scope {
  int x0, x1, y0, y1;
};

Scope LocalScope(const PlanningGrid& grid, const RobotState& robot) {
  const int v = robot.max_speed;
  return Scope{std::max(0, robot.cell.x - v), std::min(grid.width() - 1, robot.cell.x + v),
               std::max(0, robot.cell.y - v), std::min(grid.height() - 1, robot.cell.y + v)};
}

// Calls visit(index, centre) for every cell of scope.
template <typename Visit>
void ForScope(const PlanningGrid& grid, const Scope& scope, Visit visit) {
  for (int y = scope.y0; y <= scope.y1; ++y)
    for (int x = scope.x0; x <= scope.x1; ++x) visit(y * grid.width() + x, CellCentre(Cell{x, y}));
}

}  // namespace

bool OnCollisionCourse(const SensedObstacle& o, const Vec2& robot_centre, double influence_radius) {
  const Vec2 d = robot_centre - o.position;
  return d.dot(o.velocity) > 0.0 && d.norm() < influence_radius;
}

void ShapeRepulsion(const PlannerDef& def, const PlanningGrid& grid, const RobotState& robot,
                    const std::vector<const SensedObstacle*>& on_course, CostLayer* cost) {
  const Vec2 robot_centre = CellCentre(robot.cell);
  const Scope scope = LocalScope(grid, robot);
  // Cells of the scope away from the threats are cheaper than the rest of it
  // (Algorithm 2's "opposite direction"). The rest is made dearer rather than
  // the away cells cheaper, so no factor drops below 1 and A*'s heuristic
  // keeps its full strength.
  const float surroundings_factor = static_cast<float>(1.0 / def.opposite_discount);
  // The unit vectors from each threat to the robot, once per call.
  std::vector<Vec2> away;
  away.reserve(on_course.size());
  for (const SensedObstacle* o : on_course) away.push_back((robot_centre - o->position).normalized());
  ForScope(grid, scope, [&](int index, const Vec2& c) {
    if (grid.IsBlocked(index)) return;
    const Vec2 offset = c - robot_centre;
    const double length = offset.norm();
    if (length > 0.0) {
      const double edge = kOppositeConeCos * length;
      for (const Vec2& a : away)
        if (offset.dot(a) >= edge) return;  // in an away cone
    }
    cost->SetFactor(index, surroundings_factor);
  });
  // Repulsion near each threat, added on top.
  const double rho0 = def.repulsion_radius;
  for (const SensedObstacle* o : on_course) {
    ForScope(grid, scope, [&](int index, const Vec2& c) {
      if (grid.IsBlocked(index)) return;
      const double rho = std::max(kMinRho, (c - o->position).norm() - o->radius);
      if (rho >= rho0) return;
      const double term = 1.0 / rho - 1.0 / rho0;
      cost->SetFactor(index, static_cast<float>(cost->Factor(index) + def.repulsion_gain * term * term));
    });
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
