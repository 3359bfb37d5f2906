// Planner `type: apf`: Khatib's artificial potential field alone, no A*
// (O. Khatib, "Real-time obstacle avoidance for manipulators and mobile
// robots", IJRR 1986). The paper's B is A* plus a gated field; this is what
// the field does by itself, local minima included (docs/MODEL.md, "apf").
//
// The force at the robot's centre q is a conic attraction of attraction_gain
// towards the goal cell's centre plus, for every sensed obstacle, static cell
// and border wall whose surface is closer than its reach rho0, Khatib's
// repulsion eta (1/rho - 1/rho0) / rho^2 along the direction away from it
// (the gradient of eta/2 (1/rho - 1/rho0)^2), rho the distance from the
// robot's disk to the surface. The grid robot cannot follow the force
// exactly, so the command is the reachable move of greatest progress along
// it (d . F / |F|); of equal progress the one nearest its line; no move of
// positive progress: the robot waits, in a local minimum of the field.
// A continuous robot (robot.model holonomic or unicycle) follows the force
// itself: the field at its true centre, a desired velocity along the force
// at max_speed (no faster than reaches the goal's centre in one tick), and
// the command nearest it within the limits (CommandToward, as ORCA's).
#include <algorithm>
#include <cmath>
#include <limits>

#include "dynav/planner.h"
#include "dynav/planner_registry.h"
#include "plan/path_tracker.h"

namespace dynav {
namespace {

struct PotentialFieldParams final : PlannerParamsOf<PotentialFieldParams> {
  double attraction_gain = 1.0;          // zeta: the goal's pull, force units
  double repulsion_gain = 8.0;           // eta
  double repulsion_radius = 6.0;         // rho0 of obstacles, units from the surfaces
  double static_repulsion_radius = 2.0;  // rho0 of static cells and the border
  void Visit(ParamVisitor& v) override {
    constexpr double kNoMax = std::numeric_limits<double>::infinity();
    v.Number("attraction_gain", &attraction_gain, 0, kNoMax, true);
    v.Number("repulsion_gain", &repulsion_gain, 0);
    v.Number("repulsion_radius", &repulsion_radius, 0, kNoMax, true);
    v.Number("static_repulsion_radius", &static_repulsion_radius, 0, kNoMax, true);
  }
};

// The smallest surface distance the field uses, so that it stays finite.
constexpr double kMinRho = 0.05;

// Khatib's repulsion from a surface at distance rho along unit direction away.
Vec2 Repulsion(double eta, double rho0, double rho, const Vec2& away) {
  if (rho >= rho0) return Vec2::Zero();
  rho = std::max(rho, kMinRho);
  return eta * (1.0 / rho - 1.0 / rho0) / (rho * rho) * away;
}

class PotentialFieldPlanner : public Planner {
 public:
  explicit PotentialFieldPlanner(const PlannerDef& def) : params_(def.Params<PotentialFieldParams>()) {}

  PlanOutput Plan(const PlanningGrid& grid, const RobotState& robot, const std::vector<SensedObstacle>& obstacles,
                  Cell goal, CostLayer* cost) override {
    cost->Reset();
    const Vec2 q = RobotCentre(robot);
    const Vec2 force = Force(grid, robot, obstacles, q, CellCentre(goal));
    PlanOutput out;
    if (robot.kinematics.continuous()) {
      const double speed = std::min(robot.kinematics.max_speed, (CellCentre(goal) - q).norm());
      out.command = CommandToward(robot, force.norm() > 0.0 ? Vec2(force.normalized() * speed) : Vec2::Zero());
      out.path = {robot.cell};
      return out;
    }
    out.command = FollowForce(grid, robot, force);
    out.path = {robot.cell, Cell{robot.cell.x + out.command.vx, robot.cell.y + out.command.vy}};
    return out;
  }

 private:
  Vec2 Force(const PlanningGrid& grid, const RobotState& robot, const std::vector<SensedObstacle>& obstacles,
             const Vec2& q, const Vec2& goal) const {
    const PotentialFieldParams& p = params_;
    Vec2 force = Vec2::Zero();
    if ((goal - q).norm() > 0.0) force = p.attraction_gain * (goal - q).normalized();
    for (const SensedObstacle& o : obstacles) {
      const Vec2 d = q - o.position;
      if (d.norm() == 0.0) continue;
      force += Repulsion(p.repulsion_gain, p.repulsion_radius, d.norm() - o.radius - robot.radius, d.normalized());
    }
    // Static cells near the robot: the nearest point of each cell's square.
    const double rho0 = p.static_repulsion_radius;
    const int reach = static_cast<int>(std::ceil(rho0 + robot.radius)) + 1;
    for (int y = robot.cell.y - reach; y <= robot.cell.y + reach; ++y)
      for (int x = robot.cell.x - reach; x <= robot.cell.x + reach; ++x) {
        const Cell c{x, y};
        if (!grid.Contains(c) || !grid.IsStatic(c)) continue;
        const Vec2 nearest(std::clamp(q.x(), double(x), double(x + 1)), std::clamp(q.y(), double(y), double(y + 1)));
        const Vec2 d = q - nearest;
        if (d.norm() == 0.0) continue;
        force += Repulsion(p.repulsion_gain, rho0, d.norm() - robot.radius, d.normalized());
      }
    // The border's four walls.
    force += Repulsion(p.repulsion_gain, rho0, q.x() - robot.radius, Vec2(1, 0));
    force += Repulsion(p.repulsion_gain, rho0, grid.width() - q.x() - robot.radius, Vec2(-1, 0));
    force += Repulsion(p.repulsion_gain, rho0, q.y() - robot.radius, Vec2(0, 1));
    force += Repulsion(p.repulsion_gain, rho0, grid.height() - q.y() - robot.radius, Vec2(0, -1));
    return force;
  }

  // The free reachable move of greatest progress along force; ties go to
  // the move nearest the force's line, then to the first in scan order.
  static MoveCommand FollowForce(const PlanningGrid& grid, const RobotState& robot, const Vec2& force) {
    MoveCommand best;
    if (force.norm() == 0.0) return best;
    const Vec2 along = force.normalized();
    double best_progress = 1e-12, best_offset = std::numeric_limits<double>::infinity();
    const int v = robot.max_speed;
    for (int dy = -v; dy <= v; ++dy)
      for (int dx = -v; dx <= v; ++dx) {
        const Cell to{robot.cell.x + dx, robot.cell.y + dy};
        if ((dx == 0 && dy == 0) || !grid.Contains(to) || grid.IsBlocked(to) ||
            !StraightMoveIsFree(grid, robot.cell, to, robot.radius))
          continue;
        const Vec2 d(dx, dy);
        const double progress = d.dot(along);
        const double offset = std::abs(d.x() * along.y() - d.y() * along.x());
        if (progress > best_progress + 1e-12 ||
            (progress > best_progress - 1e-12 && offset < best_offset - 1e-12))
          best = MoveCommand{dx, dy}, best_progress = progress, best_offset = offset;
      }
    return best;
  }

  const PotentialFieldParams params_;
};

const PlannerRegistrar kPotentialFieldRegistrar(
    RegistrationOf<PotentialFieldParams, PotentialFieldPlanner>("apf"));

}  // namespace
}  // namespace dynav
