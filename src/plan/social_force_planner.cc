// Planner `type: social-force`: Helbing and Molnar's social force model
// (1995; src/plan/social_force.h) for the grid robot, the pedestrian model of
// SocNavBench and HuNavSim (docs/MODEL.md, "social-force").
//
// Every tick the robot is a pedestrian at its cell's centre with its velocity
// (the last command, if it moved by it) and desired direction e towards the
// goal cell's centre, or along A*'s path over the static cells (`toward`).
// The sensed obstacles repel it by their elliptical potential, the static
// cells' free-facing edges and the border by theirs; one explicit Euler step
// of one tick gives the new velocity v + F, capped at v_max sqrt(2) (the
// paper caps at a maximal speed), which is rounded to the legal move nearest
// it (the first in scan order of equal distance).
#include <cmath>
#include <limits>

#include "dynav/planner.h"
#include "dynav/planner_registry.h"
#include "plan/grid_robot.h"
#include "plan/path_tracker.h"
#include "plan/social_force.h"

namespace dynav {
namespace {

struct SocialForcePlannerParams final : PlannerParamsOf<SocialForcePlannerParams> {
  SocialForceParams model;         // the paper's names, in units and ticks
  Toward toward = Toward::kGoal;   // e points at the goal, or along A*'s static path
  void Visit(ParamVisitor& v) override {
    constexpr double kNoMax = std::numeric_limits<double>::infinity();
    v.Number("v0", &model.v0, 0, kNoMax, true);
    v.Number("tau", &model.tau, 0, kNoMax, true);
    v.Number("V0", &model.V0, 0);
    v.Number("sigma", &model.sigma, 0, kNoMax, true);
    v.Number("delta_t", &model.delta_t, 0);
    v.Number("U0", &model.U0, 0);
    v.Number("R", &model.R, 0, kNoMax, true);
    v.Number("phi", &model.phi, 0, 180);
    v.Number("c", &model.c, 0, 1);
    v.Choice("toward", &toward, {"goal", "path"});
  }
};

// Walls farther than this many R from the robot's surface push by less
// than exp(-30) of U0 / R: left out.
constexpr double kSocialWallReachInR = 30.0;

class SocialForcePlanner : public Planner {
 public:
  explicit SocialForcePlanner(const PlannerDef& def)
      : params_(def.Params<SocialForcePlannerParams>().model), toward_(def.Params<SocialForcePlannerParams>().toward) {}

  void StartRun(const RunContext&) override {
    last_.Reset();
    aim_.Reset();
  }

  PlanOutput Plan(const PlanningGrid& grid, const RobotState& robot, const std::vector<SensedObstacle>& obstacles,
                  Cell goal, CostLayer* cost) override {
    cost->Reset();
    SocialAgent self;
    const bool continuous = robot.kinematics.continuous();
    self.position = RobotCentre(robot);
    self.velocity = continuous ? robot.velocity : last_.Velocity(robot.cell);
    self.radius = robot.radius;
    const Vec2 to_goal = aim_.Aim(grid, robot, goal, toward_) - self.position;
    const Vec2 e = to_goal.norm() > 0 ? Vec2(to_goal.normalized()) : Vec2::Zero();
    std::vector<SocialAgent> others;
    others.reserve(obstacles.size());
    for (const SensedObstacle& o : obstacles) others.push_back(SocialAgent{o.position, o.velocity, o.radius});
    const std::vector<LineSegment> walls =
        StaticEdgesNear(grid, self.position, self.radius + kSocialWallReachInR * params_.R);
    Vec2 velocity = self.velocity + SocialForce(self, e, others, walls, params_);  // one tick
    const double cap = continuous ? robot.kinematics.max_speed : robot.max_speed * std::sqrt(2.0);
    if (velocity.norm() > cap) velocity *= cap / velocity.norm();

    PlanOutput out;
    if (continuous) {
      // A continuous robot takes the velocity itself, within its limits.
      out.command = CommandToward(robot, velocity);
      out.path = {robot.cell};
      return out;
    }
    out.command = NearestLegalMove(LegalMoves(grid, robot), velocity);
    out.path = {robot.cell, Cell{robot.cell.x + out.command.vx, robot.cell.y + out.command.vy}};
    last_.Record(robot.cell, out.command);
    return out;
  }

 private:
  const SocialForceParams params_;
  const Toward toward_;
  LastCommand last_;
  AimPoint aim_;
};

const PlannerRegistrar kSocialForcePlannerRegistrar(
    RegistrationOf<SocialForcePlannerParams, SocialForcePlanner>("social-force"));

}  // namespace
}  // namespace dynav
