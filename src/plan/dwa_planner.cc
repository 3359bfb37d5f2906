// Planner `type: dwa`: the dynamic window approach (D. Fox, W. Burgard and
// S. Thrun, "The dynamic window approach to collision avoidance", IEEE
// Robotics & Automation Magazine 4(1), 1997), for the continuous robots
// (docs/MODEL.md, "dwa").
//
// Every tick it samples the dynamic window, the commands reachable within
// one tick's acceleration limits (unicycle: (v, omega) on a
// samples_speed x samples_omega lattice of [v - a, v + a] x
// [omega - alpha, omega + alpha] cut to the limits, v >= 0; holonomic: a
// samples_speed x samples_speed lattice of the square of side 2 max_accel
// around the velocity, cut to the disk of max_speed). Each is held for
// horizon ticks and the robot's disk is predicted at substeps_per_tick
// instants a tick against the sensed obstacles moving on with their sensed
// velocity, the static cells and the border. A command is admissible when
// the predicted path stays clear of the obstacles, its speed can stop
// within that clearance and within the distance it travels before it would
// touch static geometry (StoppingSpeed; Fox et al.'s v <= sqrt(2 dist a)).
// Of the admissible ones it takes the greatest
//   heading_weight * heading + clearance_weight * clearance + velocity_weight * velocity,
// each term normalised by its largest value over the window (Fox et al.'s
// smoothing): heading = 1 - |error| / pi, the error between the predicted
// end heading (holonomic: the velocity) and the aim's bearing from the robot, the cell of A*'s
// static path max_speed ahead (the global path of the navigation stacks);
// clearance = the least predicted surface distance to an obstacle, capped at
// clearance_cap; velocity = speed / max_speed. No admissible command: the
// robot brakes as hard as it may. The grid robot is not its model: it waits.
#include <algorithm>
#include <cmath>
#include <limits>

#include "dynav/astar.h"
#include "dynav/planner.h"
#include "dynav/planner_registry.h"
#include "plan/grid_robot.h"
#include "plan/path_tracker.h"

namespace dynav {
namespace {

constexpr double kDwaPi = 3.141592653589793;

struct DwaParams final : PlannerParamsOf<DwaParams> {
  double heading_weight = 0.8;    // Fox et al.'s alpha
  double clearance_weight = 1.0;  // beta
  double velocity_weight = 0.1;   // gamma
  int samples_speed = 7;          // lattice points along v (holonomic: along each axis)
  int samples_omega = 11;         // unicycle: lattice points along omega
  int horizon = 6;                // ticks the command is held in prediction
  int substeps_per_tick = 4;      // predicted instants per tick
  double clearance_cap = 3.0;     // units: farther clearance scores as this
  void Visit(ParamVisitor& v) override {
    v.Number("heading_weight", &heading_weight, 0);
    v.Number("clearance_weight", &clearance_weight, 0);
    v.Number("velocity_weight", &velocity_weight, 0);
    v.Integer("samples_speed", &samples_speed, 2, 101);
    v.Integer("samples_omega", &samples_omega, 2, 101);
    v.Integer("horizon", &horizon, 1, 50);
    v.Integer("substeps_per_tick", &substeps_per_tick, 1, 32);
    v.Number("clearance_cap", &clearance_cap, 0, std::numeric_limits<double>::infinity(), true);
  }
};

double DwaWrap(double a) {
  a = std::remainder(a, 2 * kDwaPi);
  return a <= -kDwaPi ? a + 2 * kDwaPi : a;
}

// One candidate command and its predicted scores.
struct Candidate {
  MoveCommand command;
  double speed = 0.0;  // |v|
  double heading = 0.0;
  double clearance = 0.0;
};

class DwaPlanner : public Planner {
 public:
  explicit DwaPlanner(const PlannerDef& def) : params_(def.Params<DwaParams>()) {}

  void StartRun(const RunContext&) override { static_path_.Reset(); }

  PlanOutput Plan(const PlanningGrid& grid, const RobotState& robot, const std::vector<SensedObstacle>& obstacles,
                  Cell goal, CostLayer* cost) override {
    cost->Reset();
    PlanOutput out;
    out.path = {robot.cell};
    if (!robot.kinematics.continuous()) return out;  // waits
    const Vec2 aim = Aim(grid, robot, goal);
    std::vector<Candidate> window = Window(robot);
    double most_heading = 0.0, most_clearance = 0.0, most_speed = 0.0;
    std::vector<Candidate> admissible;
    for (Candidate& c : window) {
      if (!Predict(grid, robot, obstacles, aim, &c)) continue;
      admissible.push_back(c);
      most_heading = std::max(most_heading, c.heading);
      most_clearance = std::max(most_clearance, c.clearance);
      most_speed = std::max(most_speed, c.speed);
    }
    if (admissible.empty()) {
      out.command = robot.kinematics.model == RobotModel::kHolonomic
                        ? CommandToward(robot, Vec2::Zero())
                        : LimitedTwist(robot, 0.0, 0.0);
      return out;
    }
    const auto share = [](double x, double most) { return most > 0.0 ? x / most : 0.0; };
    double best = -1.0;
    for (const Candidate& c : admissible) {
      const double score = params_.heading_weight * share(c.heading, most_heading) +
                           params_.clearance_weight * share(c.clearance, most_clearance) +
                           params_.velocity_weight * share(c.speed, most_speed);
      if (score > best + 1e-12) best = score, out.command = c.command;
    }
    return out;
  }

 private:
  // The point of A*'s path over the static cells beyond the prediction's
  // reach (horizon max_speed plus the trackers' lookahead), so that no
  // predicted end passes it.
  Vec2 Aim(const PlanningGrid& grid, const RobotState& robot, Cell goal) {
    const PathResult path = static_path_.StaticPath(grid, robot.cell, goal);
    if (path.cells.size() < 2) return CellCentre(goal);
    const double reach = params_.horizon * robot.kinematics.max_speed + TrackingLookahead(robot);
    return LookaheadPoint(robot, path.cells, reach);
  }

  // The lattice of commands reachable this tick within the limits.
  std::vector<Candidate> Window(const RobotState& robot) const {
    const KinematicsDef& k = robot.kinematics;
    const int n = params_.samples_speed;
    std::vector<Candidate> window;
    const auto at = [](double lo, double hi, int i, int count) { return lo + (hi - lo) * i / (count - 1); };
    if (k.model == RobotModel::kHolonomic) {
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const Vec2 u = robot.velocity + Vec2(at(-k.max_accel, k.max_accel, i, n), at(-k.max_accel, k.max_accel, j, n));
          if (u.norm() > k.max_speed || (u - robot.velocity).norm() > k.max_accel) continue;
          Candidate c;
          c.command = MoveCommand::Velocity(u);
          c.speed = u.norm();
          window.push_back(c);
        }
      // Standing, when reachable, so that braking is always a candidate.
      if (robot.velocity.norm() <= k.max_accel) {
        Candidate c;
        c.command = MoveCommand::Velocity(Vec2::Zero());
        window.push_back(c);
      }
      return window;
    }
    const double v_lo = std::max(0.0, robot.speed - k.max_accel), v_hi = std::min(k.max_speed, robot.speed + k.max_accel);
    const double w_lo = std::max(-k.max_omega, robot.omega - k.max_alpha);
    const double w_hi = std::min(k.max_omega, robot.omega + k.max_alpha);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < params_.samples_omega; ++j) {
        Candidate c;
        c.command = MoveCommand::Twist(at(v_lo, v_hi, i, n), at(w_lo, w_hi, j, params_.samples_omega));
        c.speed = c.command.speed;
        window.push_back(c);
      }
    return window;
  }

  // Fills c's heading and clearance; false when the predicted path is not
  // clear or the speed could not stop within its clearance.
  bool Predict(const PlanningGrid& grid, const RobotState& robot, const std::vector<SensedObstacle>& obstacles,
               const Vec2& aim, Candidate* c) const {
    const bool holonomic = robot.kinematics.model == RobotModel::kHolonomic;
    const Vec2 u(c->command.velocity_x, c->command.velocity_y);
    const int steps = params_.horizon * params_.substeps_per_tick;
    double clearance = std::numeric_limits<double>::infinity();  // to the obstacles
    double static_hit = -1.0;  // distance travelled to the first static contact; none
    Vec2 p = robot.position;
    double heading = robot.heading;
    for (int s = 1; s <= steps; ++s) {
      const double t = double(s) / params_.substeps_per_tick;  // ticks ahead
      if (holonomic) {
        p = robot.position + u * t;
      } else {
        const double half = 0.5 * c->command.omega * t;
        const double chord = c->command.speed * t * (half == 0.0 ? 1.0 : std::sin(half) / half);
        p = robot.position + chord * Vec2(std::cos(robot.heading + half), std::sin(robot.heading + half));
        heading = robot.heading + c->command.omega * t;
      }
      // Static geometry, as Fox et al.: the distance travelled before the
      // path would hit it, which the speed must be able to stop within.
      if (static_hit < 0.0 && StaticClearance(grid, p, robot.radius) <= 0.0)
        static_hit = c->speed * std::max(0.0, t - 1.0 / params_.substeps_per_tick);
      for (const SensedObstacle& o : obstacles)
        clearance = std::min(clearance, (p - (o.position + o.velocity * t)).norm() - o.radius - robot.radius);
      if (clearance <= 0.0) return false;
    }
    const double a = robot.kinematics.max_accel;
    if (static_hit >= 0.0 && c->speed > StoppingSpeed(static_hit, a)) return false;
    if (c->speed > StoppingSpeed(clearance, a)) return false;
    // The bearing from where the robot is now: from the predicted end it
    // would flip as the end passes the aim near the goal.
    const Vec2 to_aim = aim - robot.position;
    const double facing = holonomic ? (c->speed > 0.0 ? std::atan2(u.y(), u.x()) : robot.heading) : heading;
    const double error = to_aim.norm() > 1e-9 ? DwaWrap(std::atan2(to_aim.y(), to_aim.x()) - facing) : 0.0;
    c->heading = 1.0 - std::abs(error) / kDwaPi;
    if (holonomic && c->speed == 0.0) c->heading = 0.0;  // standing heads nowhere
    c->clearance = std::min(clearance, params_.clearance_cap);
    return true;
  }

  // The robot disk's surface distance to the border and the static cells
  // near p.
  static double StaticClearance(const PlanningGrid& grid, const Vec2& p, double r) {
    double d = std::min({p.x(), grid.width() - p.x(), p.y(), grid.height() - p.y()}) - r;
    const int reach = static_cast<int>(std::ceil(r)) + 1;
    const Cell at = CellAt(p);
    for (int y = at.y - reach; y <= at.y + reach; ++y)
      for (int x = at.x - reach; x <= at.x + reach; ++x) {
        if (!grid.Contains(Cell{x, y}) || !grid.IsStatic(Cell{x, y})) continue;
        const Vec2 nearest(std::clamp(p.x(), double(x), x + 1.0), std::clamp(p.y(), double(y), y + 1.0));
        d = std::min(d, (p - nearest).norm() - r);
      }
    return d;
  }

  const DwaParams params_;
  AimPoint static_path_;  // A* over the static cells
};

const PlannerRegistrar kDwaRegistrar(RegistrationOf<DwaParams, DwaPlanner>("dwa"));

}  // namespace
}  // namespace dynav
