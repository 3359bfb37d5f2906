// ValidateWorld: the world file's bounds for a WorldDef however it was made.
#include "dynav/validate_world.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <typeinfo>

#include "dynav/input_error.h"
#include "dynav/planner_registry.h"
#include "world/world_keys.h"
#include "world/world_limits.h"
#include "world/yaml_message.h"

namespace dynav {

std::string NameProblem(const std::string& name) {
  if (name.size() > kMaxNameLength)
    return "is too long: " + std::to_string(name.size()) + " characters, at most " +
           std::to_string(kMaxNameLength);
  bool ok = !name.empty() && name[0] != '.';
  for (char c : name)
    ok = ok && ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                c == '_' || c == '-');
  return ok ? "" : "is not a safe name (use letters, digits, '.', '_' and '-', not starting with '.')";
}

// Friction is 0 and restitution 1, so the total kinetic energy
// sum m_i v_i^2 / 2 (mass pi r^2) is conserved and no obstacle exceeds
// sqrt(sum m_i v_i^2 / m_min): for n equal disks at speed v, sqrt(n) v.
// Collisions do hand one obstacle far more than its share (12 disks starting
// at 7.5 were seen at 20).
double ObstacleSpeedBound(const ObstaclesDef& obstacles) {
  if (!obstacles.has_list) return std::sqrt(static_cast<double>(obstacles.count)) * obstacles.max_speed;
  double r_min = 0.0, sum = 0.0;  // sum of r_i^2 v_i^2: twice the energy over pi
  for (const ObstacleSpec& o : obstacles.list) {
    if (r_min == 0.0 || o.radius < r_min) r_min = o.radius;
    sum += o.radius * o.radius * o.velocity.squaredNorm();
  }
  return r_min > 0.0 ? std::sqrt(sum) / r_min : 0.0;
}

// What to do about a speed bound of per_tick units a tick: the substeps it
// needs, or, beyond the most the loader accepts, what lowering is left.
std::string SubstepsAdvice(double per_tick, const std::string& lower) {
  const double needed = std::ceil(kSpeedHeadroom * per_tick / kMaxUnitsPerStep);
  if (needed <= kMaxSubsteps)
    return "raise physics.substeps to " + std::to_string(static_cast<int>(needed)) + " or more, or " + lower;
  return lower + ": even physics.substeps " + std::to_string(kMaxSubsteps) + ", the most allowed, keeps only " +
         yaml::FormatNumber(kMaxUnitsPerStep * kMaxSubsteps / kSpeedHeadroom) + " units per tick";
}

std::string CrowdSpeedProblem(const ObstaclesDef& obstacles, const PhysicsDef& physics) {
  const double clamp = kMaxUnitsPerStep * physics.substeps;
  if (kSpeedHeadroom * obstacles.max_speed <= clamp) return "";
  return "agents at max_speed " + yaml::FormatNumber(obstacles.max_speed) +
         " would reach Box2D's clamp of 2 units per step with physics.substeps " +
         std::to_string(physics.substeps) + " (the speed plus 5 % must stay within " +
         yaml::FormatNumber(clamp) + " units per tick): " + SubstepsAdvice(obstacles.max_speed, "lower max_speed") +
         " (docs/MODEL.md, \"Speed\")";
}

std::string SpeedProblem(const ObstaclesDef& obstacles, const PhysicsDef& physics) {
  if (obstacles.IsCrowd()) return CrowdSpeedProblem(obstacles, physics);
  const double bound = ObstacleSpeedBound(obstacles);
  const double clamp = kMaxUnitsPerStep * physics.substeps;
  if (kSpeedHeadroom * bound <= clamp) return "";
  const std::string how =
      obstacles.has_list ? "the listed obstacles"
                         : std::to_string(obstacles.count) + " obstacles at speed " +
                               yaml::FormatNumber(obstacles.max_speed);
  return how + " can reach " + yaml::FormatNumber(bound) +
         " units per tick between them (the kinetic-energy bound sqrt(sum m v^2 / m_min)); Box2D "
         "clamps a body to 2 units per step for good, and with physics.substeps " +
         std::to_string(physics.substeps) + " the bound plus 5 % must stay within " +
         yaml::FormatNumber(clamp / kSpeedHeadroom) + ": " + SubstepsAdvice(bound, "lower the speeds or the count") +
         " (docs/MODEL.md, \"Speed\")";
}

std::string CrowdLayoutProblem(const WorldDef& world, int* agent) {
  *agent = -1;
  const ObstaclesDef& o = world.obstacles;
  const CrowdDef& crowd = o.crowd;
  const ArenaDef& arena = world.arena;
  auto inside = [&](const Vec2& p, double r) {
    return p.x() >= r && p.y() >= r && p.x() <= arena.width - r && p.y() <= arena.height - r;
  };
  auto point = [](const Vec2& p) { return "(" + yaml::FormatNumber(p.x()) + ", " + yaml::FormatNumber(p.y()) + ")"; };
  if (crowd.scenario != CrowdScenario::kAgents) {
    const Vec2 centre = crowd.has_centre ? crowd.centre : Vec2(arena.width / 2.0, arena.height / 2.0);
    const double reach = crowd.radius + o.radius;
    if (!inside(centre + Vec2(reach, reach), 0.0) || !inside(centre - Vec2(reach, reach), 0.0))
      return std::string(crowd.scenario == CrowdScenario::kCircleCrossing ? "the circle" : "the square") +
             " of radius " + yaml::FormatNumber(crowd.radius) + " around " + point(centre) +
             " with agents of radius " + yaml::FormatNumber(o.radius) + " does not lie inside the " +
             std::to_string(arena.width) + " x " + std::to_string(arena.height) + " arena";
    constexpr double kPi = 3.14159265358979323846;
    if (crowd.scenario == CrowdScenario::kCircleCrossing && crowd.placement == CrowdPlacement::kEven &&
        o.count >= 2 && 2.0 * crowd.radius * std::sin(kPi / o.count) < 2.0 * o.radius)
      return std::to_string(o.count) + " agents of radius " + yaml::FormatNumber(o.radius) +
             " evenly spaced on a circle of radius " + yaml::FormatNumber(crowd.radius) +
             " overlap (neighbours " + yaml::FormatNumber(2.0 * crowd.radius * std::sin(kPi / o.count)) +
             " apart, centre to centre)";
    return "";
  }
  const Vec2 robot = CellCentre(world.robot.start);
  for (size_t i = 0; i < crowd.agents.size(); ++i) {
    *agent = static_cast<int>(i);
    const AgentSpec& a = crowd.agents[i];
    for (const auto& [name, p] : {std::make_pair("start", a.start), std::make_pair("goal", a.goal)}) {
      if (!inside(p, a.radius))
        return std::string("the ") + name + " disk of radius " + yaml::FormatNumber(a.radius) + " at " + point(p) +
               " does not lie inside the arena";
      Cell blocked;
      if (arena.DiskOverlapsBlocked(p, a.radius, &blocked))
        return std::string("the ") + name + " disk at " + point(p) + " overlaps the blocked cell " +
               yaml::CellText(blocked);
    }
    if ((a.start - robot).norm() < a.radius + world.robot.radius)
      return "starts overlapping the robot at its start " + yaml::CellText(world.robot.start);
    for (size_t j = 0; j < i; ++j)
      if ((a.start - crowd.agents[j].start).norm() < a.radius + crowd.agents[j].radius)
        return "starts overlapping agent " + std::to_string(j);
  }
  *agent = -1;
  return "";
}

namespace {

class Checker {
 public:
  explicit Checker(const WorldDef& world) : file_(world.source_path) {}

  [[noreturn]] void Fail(const std::string& field, const std::string& message) const {
    throw InputError(file_, field + ": " + message);
  }
  void Int(const std::string& field, int value, int min, int max) const {
    if (value < min || value > max)
      Fail(field, "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " +
                      std::to_string(value));
  }
  // [min, inf), or (min, inf) when open; max closes it on the right.
  void Real(const std::string& field, double value, double min, bool open,
            double max = INFINITY) const {
    const bool ok = std::isfinite(value) && (open ? value > min : value >= min) && value <= max;
    if (!ok)
      Fail(field, std::string("must be ") +
                      (max == INFINITY ? (open ? "> " : ">= ") + yaml::FormatNumber(min)
                                       : std::string("in ") + (open ? "(" : "[") + yaml::FormatNumber(min) +
                                             ", " + yaml::FormatNumber(max) + "]") +
                      ", got " + yaml::FormatNumber(value));
  }

 private:
  std::string file_;
};

void CheckRobotCell(const Checker& check, const std::string& field, Cell cell, const WorldDef& world) {
  const ArenaDef& arena = world.arena;
  if (!arena.Contains(cell)) check.Fail(field, yaml::CellText(cell) + " lies outside the arena");
  if (arena.IsBlocked(cell)) check.Fail(field, yaml::CellText(cell) + " is a blocked cell");
  const Vec2 c = CellCentre(cell);
  const double r = world.robot.radius;
  if (c.x() < r || c.y() < r || arena.width - c.x() < r || arena.height - c.y() < r)
    check.Fail(field, "the robot's disk on " + yaml::CellText(cell) + " reaches out of the arena");
  Cell blocked;
  if (arena.DiskOverlapsBlocked(c, r, &blocked))
    check.Fail(field, "the robot's disk on " + yaml::CellText(cell) + " overlaps the blocked cell " +
                          yaml::CellText(blocked));
}

void CheckCrowd(const Checker& check, const WorldDef& world) {
  const ObstaclesDef& o = world.obstacles;
  const CrowdDef& c = o.crowd;
  if (o.has_list) check.Fail("obstacles.list", "lists ballistic obstacles; a crowd's agents are obstacles.crowd.agents");
  check.Real("obstacles.max_speed", o.max_speed, 0, true);
  check.Real("obstacles.crowd.radius", c.radius, 0, true);
  check.Real("obstacles.crowd.preferred_speed", c.preferred_speed, 0, true, o.max_speed);
  if (!(c.arrival_distance < 0.0)) check.Real("obstacles.crowd.arrival_distance", c.arrival_distance, 0, true);
  if (c.has_centre && !(std::isfinite(c.centre.x()) && std::isfinite(c.centre.y())))
    check.Fail("obstacles.crowd.centre", "must be finite");
  check.Real("obstacles.crowd.personal_distance", c.personal_distance, 0, false);
  check.Real("obstacles.crowd.orca.neighbor_dist", c.orca.neighbor_dist, 0, true);
  check.Int("obstacles.crowd.orca.max_neighbors", c.orca.max_neighbors, 1, kMaxCrowdNeighbors);
  check.Real("obstacles.crowd.orca.time_horizon", c.orca.time_horizon, 0, true);
  check.Real("obstacles.crowd.orca.time_horizon_obst", c.orca.time_horizon_obst, 0, true);
  const CrowdSocialForceDef& f = c.social_force;
  check.Real("obstacles.crowd.social_force.tau", f.tau, 0, true);
  check.Real("obstacles.crowd.social_force.V0", f.V0, 0, false);
  check.Real("obstacles.crowd.social_force.sigma", f.sigma, 0, true);
  check.Real("obstacles.crowd.social_force.delta_t", f.delta_t, 0, false);
  check.Real("obstacles.crowd.social_force.U0", f.U0, 0, false);
  check.Real("obstacles.crowd.social_force.R", f.R, 0, true);
  check.Real("obstacles.crowd.social_force.phi", f.phi, 0, true, 180);
  check.Real("obstacles.crowd.social_force.c", f.c, 0, false, 1);
  if (c.scenario == CrowdScenario::kAgents && c.agents.size() > kMaxListedObstacles)
    check.Fail("obstacles.crowd.agents", "lists " + std::to_string(c.agents.size()) + " agents, at most " +
                                             std::to_string(kMaxListedObstacles) + " are allowed");
  for (size_t i = 0; c.scenario == CrowdScenario::kAgents && i < c.agents.size(); ++i)
    check.Real("obstacles.crowd.agents[" + std::to_string(i) + "].radius", c.agents[i].radius, 0, true);
  int agent = -1;
  if (const std::string problem = CrowdLayoutProblem(world, &agent); !problem.empty())
    check.Fail(agent >= 0 ? "obstacles.crowd.agents[" + std::to_string(agent) + "]" : "obstacles.crowd.radius",
               problem);
}

void CheckObstacles(const Checker& check, const WorldDef& world) {
  const ObstaclesDef& o = world.obstacles;
  const ArenaDef& arena = world.arena;
  check.Int("obstacles.count", o.count, 0, kMaxObstacleCount);
  check.Real("obstacles.radius", o.radius, 0, true);
  check.Real("obstacles.max_speed", o.max_speed, 0, false);
  check.Real("obstacles.spawn_clearance", o.spawn_clearance, 0, false);
  if (o.list.size() > kMaxListedObstacles)
    check.Fail("obstacles.list", "lists " + std::to_string(o.list.size()) + " obstacles, at most " +
                                     std::to_string(kMaxListedObstacles) + " are allowed");
  const Vec2 start = CellCentre(world.robot.start);
  for (size_t i = 0; o.has_list && i < o.list.size(); ++i) {
    const std::string field = "obstacles.list[" + std::to_string(i) + "]";
    const ObstacleSpec& s = o.list[i];
    check.Real(field + ".radius", s.radius, 0, true);
    const double r = s.radius;
    if (!std::isfinite(s.position.x()) || !std::isfinite(s.position.y()) || s.position.x() < r ||
        s.position.y() < r || s.position.x() > arena.width - r || s.position.y() > arena.height - r)
      check.Fail(field, "the disk does not lie inside the arena");
    if (!std::isfinite(s.velocity.x()) || !std::isfinite(s.velocity.y()))
      check.Fail(field + ".velocity", "must be finite");
    if ((s.position - start).norm() < r + world.robot.radius)
      check.Fail(field, "overlaps the robot at its start " + yaml::CellText(world.robot.start));
    for (size_t j = 0; j < i; ++j)
      if ((s.position - o.list[j].position).norm() < r + o.list[j].radius)
        check.Fail(field, "overlaps obstacles.list[" + std::to_string(j) + "]");
    if (arena.DiskOverlapsBlocked(s.position, r)) check.Fail(field, "overlaps a blocked cell");
  }
  if (const std::string problem = SpeedProblem(o, world.physics); !problem.empty())
    check.Fail(o.has_list ? "obstacles.list" : "obstacles.max_speed", problem);
  check.Int("obstacles.behaviour", static_cast<int>(o.behaviour), 0, static_cast<int>(kObstacleBehaviours.size()) - 1);
  if (o.IsCrowd()) CheckCrowd(check, world);
}

// Checks every parameter against the bounds its type names: the rule set
// the loader applies at each key, here for worlds however they were made.
class ParamChecker : public ParamVisitor {
 public:
  ParamChecker(const Checker& check, std::string at) : check_(check), at_(std::move(at)) {}
  void Number(const char* key, double* value, double min, double max, bool min_open) override {
    check_.Real(at_ + "." + key, *value, min, min_open, max);
  }
  void Integer(const char* key, int* value, int min, int max) override {
    check_.Int(at_ + "." + key, *value, min, max);
  }
  void Word(const char* key, int* index, const std::vector<std::string>& words) override {
    check_.Int(at_ + "." + key, *index, 0, static_cast<int>(words.size()) - 1);
  }

 private:
  const Checker& check_;
  std::string at_;
};

// robot.model and its limits (the loader's bounds, world_limits.h).
void CheckKinematics(const Checker& check, const RobotDef& robot) {
  const KinematicsDef& k = robot.kinematics;
  check.Int("robot.model", static_cast<int>(k.model), 0, static_cast<int>(kRobotModels.size()) - 1);
  if (!k.continuous()) return;
  check.Real("robot.max_speed", k.max_speed, 0, true, kMaxRobotSpeed);
  check.Real("robot.max_accel", k.max_accel, 0, true, kMaxRobotAccel);
  if (robot.max_speed != std::max(1, static_cast<int>(std::ceil(k.max_speed - 1e-9))))
    check.Fail("robot.max_speed", "the grid's max_speed " + std::to_string(robot.max_speed) +
                                      " is not the ceiling of the continuous robot's " + yaml::FormatNumber(k.max_speed));
  if (k.model != RobotModel::kUnicycle) return;
  check.Real("robot.max_omega", k.max_omega, 0, true, kMaxRobotOmega);
  check.Real("robot.max_alpha", k.max_alpha, 0, true, kMaxRobotAlpha);
  if (!std::isnan(k.heading))
    check.Real("robot.heading", k.heading, -kMaxRobotAlpha, false, kMaxRobotAlpha);
}

void CheckPlanner(const Checker& check, const PlannerDef& p) {
  const std::string at = "planners." + p.name;
  const PlannerRegistration* type = FindPlannerType(p.type);
  if (type == nullptr) check.Fail(at + ".type", "'" + p.type + "' is not a registered planner type");
  check.Real(at + ".safety_margin", p.sensing.safety_margin, 0, false);
  check.Real(at + ".sensing_radius", p.sensing.sensing_radius, 0, true);
  const std::unique_ptr<PlannerParams> params = ParamsOrDefaults(p, *type);
  const std::unique_ptr<PlannerParams> defaults = type->make_params();
  if (typeid(*params) != typeid(*defaults))
    check.Fail(at, "holds the parameters of another type than its type " + p.type);
  ParamChecker checker(check, at);
  params->Visit(checker);
}

}  // namespace

void ValidateWorld(const WorldDef& world) {
  const Checker check(world);
  if (const std::string problem = NameProblem(world.name); !problem.empty())
    check.Fail("name", yaml::Quote(world.name) + " " + problem);
  check.Int("runs", world.runs, 1, kMaxRuns);
  check.Int("max_ticks", world.max_ticks, 1, kMaxTicks);
  const ArenaDef& arena = world.arena;
  check.Int("arena.width", arena.width, 1, kMaxSide);
  check.Int("arena.height", arena.height, 1, kMaxSide);
  if (!arena.blocked.empty() && arena.blocked.size() != static_cast<size_t>(arena.width) * arena.height)
    check.Fail("arena.blocked", "holds " + std::to_string(arena.blocked.size()) + " cells, the arena " +
                                    std::to_string(static_cast<size_t>(arena.width) * arena.height));
  check.Int("physics.substeps", world.physics.substeps, 1, kMaxSubsteps);
  const RobotDef& robot = world.robot;
  check.Real("robot.radius", robot.radius, 0, true);
  check.Int("robot.max_speed", robot.max_speed, 1, kMaxRobotSpeed);
  if (!(robot.goal_tolerance < 0.0))  // negative: the default, v_max
    check.Real("robot.goal_tolerance", robot.goal_tolerance, 0, false);
  const SensorDef& sensor = robot.sensor;
  check.Int("robot.sensor.type", static_cast<int>(sensor.type), 0, static_cast<int>(kSensorTypes.size()) - 1);
  check.Real("robot.sensor.radius", sensor.radius, 0, true);
  check.Real("robot.sensor.fov", sensor.fov, 0, true, 360);
  check.Int("robot.sensor.beams", sensor.beams, 1, kMaxLidarBeams);
  check.Real("robot.sensor.noise.position", sensor.noise_position, 0, false);
  check.Real("robot.sensor.noise.velocity", sensor.noise_velocity, 0, false);
  check.Real("robot.sensor.dropout", sensor.dropout, 0, false, 1);
  check.Int("robot.sensor.latency", sensor.latency, 0, kMaxSensorLatency);
  CheckKinematics(check, robot);
  CheckRobotCell(check, "robot.start", robot.start, world);
  CheckRobotCell(check, "robot.goal", robot.goal, world);
  if (robot.start == robot.goal) check.Fail("robot.goal", "the goal " + yaml::CellText(robot.goal) + " equals the start");
  if (2 * world.obstacles.radius > std::min(arena.width, arena.height))
    check.Fail("obstacles.radius", "a disk of radius " + yaml::FormatNumber(world.obstacles.radius) +
                                       " does not fit in the arena");
  CheckObstacles(check, world);
  if (world.planners.empty()) check.Fail("planners", "lists no planner");
  std::set<std::string> names;
  for (const PlannerDef& p : world.planners) {
    if (const std::string problem = NameProblem(p.name); !problem.empty())
      check.Fail("planners", "planner name " + yaml::Quote(p.name) + " " + problem);
    if (!names.insert(p.name).second) check.Fail("planners." + p.name, "is named twice");
    CheckPlanner(check, p);
    if (world.obstacles.IsCrowd() && world.obstacles.crowd.sees_robot && p.type == "oracle")
      check.Fail("planners." + p.name, OracleUnavailable(p.name));
  }
}

}  // namespace dynav
