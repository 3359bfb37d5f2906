// Planner `type: orca`: optimal reciprocal collision avoidance (van den Berg,
// Guy, Lin and Manocha 2011; src/plan/orca.h) for the grid robot, the
// baseline of CrowdNav and its peers (docs/MODEL.md, "orca").
//
// Every tick the robot is an ORCA agent at its cell's centre with its
// velocity (the last command, if it moved by it), radius r_r, the disk of
// max speed v_max sqrt(2) (the smallest holding the move set) and the
// preferred velocity preferred_speed towards the goal cell's centre, or
// along A*'s path over the static cells (`toward`; the whole way when
// nearer). Sensed obstacles are passive disks: they do not
// avoid the robot, so the robot takes the whole of u (no u/2). Static cells'
// free-facing edges and the border are segments (time_horizon_obst). The
// ORCA velocity is rounded to the move set: of the legal moves, those of
// least violation of the obstacles' ORCA half-planes (every move inside all
// of them ties at 0; the static half-planes shape the ORCA velocity, and the
// legality test keeps the move clear of static cells), and of those the
// nearest the ORCA velocity, the first in scan order.
#include <cmath>
#include <limits>

#include "dynav/planner.h"
#include "dynav/planner_registry.h"
#include "plan/grid_robot.h"
#include "plan/orca.h"
#include "plan/path_tracker.h"

namespace dynav {
namespace {

struct OrcaPlannerParams final : PlannerParamsOf<OrcaPlannerParams> {
  double neighbor_dist = 15.0;     // units: only obstacles whose centres are closer count
  int max_neighbors = 10;          // of those, the nearest this many
  double time_horizon = 5.0;       // tau, ticks: collision-free this long against obstacles
  double time_horizon_obst = 0.5;  // tau for static cells and the border, ticks
  double preferred_speed = 1.0;    // |v_pref|, units per tick
  Toward toward = Toward::kGoal;   // v_pref points at the goal, or along A*'s static path
  void Visit(ParamVisitor& v) override {
    constexpr double kNoMax = std::numeric_limits<double>::infinity();
    v.Number("neighbor_dist", &neighbor_dist, 0, kNoMax, true);
    v.Integer("max_neighbors", &max_neighbors, 0, 1000);
    v.Number("time_horizon", &time_horizon, 0, kNoMax, true);
    v.Number("time_horizon_obst", &time_horizon_obst, 0, kNoMax, true);
    v.Number("preferred_speed", &preferred_speed, 0, kNoMax, true);
    v.Choice("toward", &toward, {"goal", "path"});
  }
};

class OrcaPlanner : public Planner {
 public:
  explicit OrcaPlanner(const PlannerDef& def) : params_(def.Params<OrcaPlannerParams>()) {}

  void StartRun(const RunContext&) override {
    last_.Reset();
    aim_.Reset();
  }

  PlanOutput Plan(const PlanningGrid& grid, const RobotState& robot, const std::vector<SensedObstacle>& obstacles,
                  Cell goal, CostLayer* cost) override {
    cost->Reset();
    const OrcaParams orca{params_.neighbor_dist, params_.max_neighbors, params_.time_horizon,
                          params_.time_horizon_obst};
    // The robot is agents[0]; the sensed obstacles follow as passive disks.
    std::vector<OrcaAgent> agents;
    agents.reserve(obstacles.size() + 1);
    OrcaAgent self;
    const bool continuous = robot.kinematics.continuous();
    self.position = RobotCentre(robot);
    self.velocity = continuous ? robot.velocity : last_.Velocity(robot.cell);
    self.radius = robot.radius;
    self.max_speed = continuous ? robot.kinematics.max_speed : robot.max_speed * std::sqrt(2.0);
    const Vec2 to_goal = aim_.Aim(grid, robot, goal, params_.toward) - self.position;
    const double distance = to_goal.norm();
    if (distance > 0) self.pref_velocity = to_goal * (std::min(params_.preferred_speed, distance) / distance);
    agents.push_back(self);
    for (const SensedObstacle& o : obstacles) {
      OrcaAgent a;
      a.position = o.position, a.velocity = o.velocity, a.radius = o.radius, a.avoids = false;
      agents.push_back(a);
    }
    std::vector<int> neighbours;
    OrcaNeighbourIndex(agents).Neighbours(0, orca, &neighbours);
    const std::vector<LineSegment> walls =
        StaticEdgesNear(grid, self.position, orca.time_horizon_obst * self.max_speed + self.radius);
    size_t static_count = 0;
    const std::vector<OrcaHalfPlane> planes = OrcaHalfPlanes(self, agents, neighbours, walls, orca, 1.0, &static_count);
    const Vec2 velocity = OrcaVelocityFromHalfPlanes(self, planes, static_count);

    PlanOutput out;
    if (continuous) {
      // A continuous robot takes the ORCA velocity itself, within its limits.
      out.command = CommandToward(robot, velocity);
      out.path = {robot.cell};
      return out;
    }
    // Static cells are the legality test's (exact for this tick): the
    // rounding weighs the obstacles' half-planes only.
    const std::vector<OrcaHalfPlane> obstacle_planes(planes.begin() + static_count, planes.end());
    out.command = RoundToMoves(LegalMoves(grid, robot), obstacle_planes, velocity);
    out.path = {robot.cell, Cell{robot.cell.x + out.command.vx, robot.cell.y + out.command.vy}};
    last_.Record(robot.cell, out.command);
    return out;
  }

 private:
  // Least violation of the half-planes first (clipped at 0), then nearest velocity.
  static MoveCommand RoundToMoves(const std::vector<MoveCommand>& moves, const std::vector<OrcaHalfPlane>& planes,
                                  const Vec2& velocity) {
    double least = std::numeric_limits<double>::infinity();
    std::vector<MoveCommand> kept;
    for (const MoveCommand& m : moves) {
      const double violation = std::max(0.0, MaxViolation(planes, Vec2(m.vx, m.vy)));
      if (violation < least - 1e-9) least = violation, kept.clear();
      if (violation <= least + 1e-9) kept.push_back(m);
    }
    return NearestLegalMove(kept, velocity);
  }

  const OrcaPlannerParams params_;
  LastCommand last_;
  AimPoint aim_;
};

const PlannerRegistrar kOrcaPlannerRegistrar(RegistrationOf<OrcaPlannerParams, OrcaPlanner>("orca"));

}  // namespace
}  // namespace dynav
