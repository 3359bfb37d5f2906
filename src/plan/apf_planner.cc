#include "plan/apf_planner.h"

#include <algorithm>
#include <cmath>

namespace dynav {
namespace {

// Smallest surface distance used in the repulsion term, so it stays finite.
constexpr double kMinRho = 0.05;
// cos(45 degrees): half-angle of the cone of "opposite" cells.
constexpr double kOppositeConeCos = 0.70710678118654752;

// Calls visit(index, centre) for every cell whose centre lies within radius
// of centre.
template <typename Visit>
void ForCellsWithin(const PlanningGrid& grid, const Vec2& centre, double radius, Visit visit) {
  const int x0 = std::max(0, static_cast<int>(std::floor(centre.x() - radius)));
  const int x1 = std::min(grid.width() - 1, static_cast<int>(std::floor(centre.x() + radius)));
  const int y0 = std::max(0, static_cast<int>(std::floor(centre.y() - radius)));
  const int y1 = std::min(grid.height() - 1, static_cast<int>(std::floor(centre.y() + radius)));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const Vec2 c = CellCentre(Cell{x, y});
      if ((c - centre).squaredNorm() <= radius * radius) visit(y * grid.width() + x, c);
    }
  }
}

}  // namespace

bool OnCollisionCourse(const SensedObstacle& o, const Vec2& robot_centre, double influence_radius) {
  const Vec2 d = robot_centre - o.position;
  return d.dot(o.velocity) > 0.0 && d.norm() < influence_radius;
}

void ShapeRepulsion(const PlannerDef& def, const PlanningGrid& grid, const Vec2& robot_centre,
                    const std::vector<const SensedObstacle*>& on_course, CostLayer* cost) {
  // Cells away from the threats are cheaper than the rest of the robot's
  // surroundings (Algorithm 2's "opposite direction"). The rest is made
  // dearer rather than the away cells cheaper, so no factor drops below 1 and
  // A*'s heuristic keeps its full strength.
  const float surroundings_factor = static_cast<float>(1.0 / def.opposite_discount);
  // The unit vectors from each threat to the robot, once per call.
  std::vector<Vec2> away;
  away.reserve(on_course.size());
  for (const SensedObstacle* o : on_course) away.push_back((robot_centre - o->position).normalized());
  ForCellsWithin(grid, robot_centre, def.influence_radius, [&](int index, const Vec2& c) {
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
    ForCellsWithin(grid, o->position, o->radius + rho0, [&](int index, const Vec2& c) {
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
  if (!on_course.empty()) ShapeRepulsion(def_, grid, robot_centre, on_course, cost);

  PlanOutput out = SearchAndMove(grid, robot, goal, cost);
  out.repulsion_active = !on_course.empty();
  for (const SensedObstacle* o : on_course) out.collision_course_ids.push_back(o->id);
  return out;
}

}  // namespace dynav
