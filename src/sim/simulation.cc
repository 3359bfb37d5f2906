// The tick loop: sense, rasterize, plan, act, collide, record.
#include "dynav/simulation.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "collision/swept_box.h"
#include "collision/swept_circle.h"
#include "grid/rasterizer.h"
#include "sim/obstacle_course.h"
#include "collision/robot_motion.h"
#include "sim/sensor.h"
#include "base/random.h"

namespace dynav {
namespace {

bool AtGoal(const WorldDef& world, Cell cell) {
  const RobotDef& robot = world.robot;
  return cell == robot.goal ||
         (CellCentre(cell) - CellCentre(robot.goal)).norm() < robot.EffectiveGoalTolerance();
}

// A continuous robot's goal test: its centre, not its cell's.
// A crowd's discomfort (runs.csv discomfort_ticks, the record's first
// counter): the tick came closer to an agent than the personal distance.
void CountDiscomfort(const WorldDef& world, double tick_min_distance, RunRecord* record) {
  if (world.obstacles.IsCrowd() && tick_min_distance < world.obstacles.crowd.personal_distance)
    ++record->counters.front().second;
}

bool AtGoal(const WorldDef& world, const RobotState& robot) {
  if (!robot.kinematics.continuous()) return AtGoal(world, robot.cell);
  return robot.cell == world.robot.goal ||
         (robot.position - CellCentre(world.robot.goal)).norm() < world.robot.EffectiveGoalTolerance();
}

// The robot at the start of a run: a continuous one at its start cell's
// centre, standing, a unicycle heading at the goal unless robot.heading says.
RobotState StartingRobot(const RobotDef& def) {
  RobotState robot{def.start, def.max_speed, def.radius};
  robot.kinematics = def.kinematics;
  robot.position = CellCentre(def.start);
  if (def.kinematics.model == RobotModel::kUnicycle) {
    const Vec2 to_goal = CellCentre(def.goal) - robot.position;
    robot.heading = std::isnan(def.kinematics.heading) ? std::atan2(to_goal.y(), to_goal.x())
                                                       : WrapAngle(def.kinematics.heading);
  }
  return robot;
}

void AppendSamples(int substep, const Vec2& robot_position, const Vec2& robot_velocity,
                   double robot_radius, const std::vector<ObstacleState>& obstacles,
                   std::vector<BodySample>* samples, double robot_heading = 0.0) {
  samples->push_back(BodySample{substep, true, 0, robot_position, robot_velocity, robot_radius, robot_heading});
  for (size_t i = 0; i < obstacles.size(); ++i) {
    const ObstacleState& o = obstacles[i];
    samples->push_back(BodySample{substep, false, static_cast<int>(i), o.position, o.velocity, o.radius, 0.0});
  }
}

// Whether command lies within the robot's limits (SPEC section 2).
bool WithinLimits(MoveCommand command, int max_speed) {
  return command.vx >= -max_speed && command.vx <= max_speed && command.vy >= -max_speed &&
         command.vy <= max_speed;
}

// What RunRecord::message says of an invalid run; problem is
// Simulation::CommandProblem's.
std::string InvalidCommandMessage(const RunRecord& record, int tick, const std::string& problem) {
  return "planner '" + record.planner + "' at run " + std::to_string(record.run) + ", tick " +
         std::to_string(tick) + " commanded " + problem + "; the run ends invalid";
}

// Running mean and maximum of the planning time.
struct PlanTimer {
  double total_us = 0.0;
  double max_us = 0.0;
  int count = 0;
  void Add(double us) {
    total_us += us;
    max_us = std::max(max_us, us);
    ++count;
  }
};

// The run's sums of the counters its planner's type declares, all starting
// at 0 so that a counter the run never touched still has its column.
class RunCounters {
 public:
  explicit RunCounters(const PlannerDef& planner) : planner_(planner.name) {
    if (const PlannerRegistration* r = FindPlannerType(planner.type))
      for (const std::string& name : r->counters) totals_.emplace_back(name, 0);
  }
  void Add(const std::vector<CounterIncrement>& increments) {
    for (const CounterIncrement& increment : increments) {
      auto it = std::find_if(totals_.begin(), totals_.end(), [&](const auto& t) { return t.first == increment.name; });
      if (it == totals_.end())
        throw std::logic_error("planner '" + planner_ + "' counts '" + increment.name +
                               "', which its type's registration does not declare");
      it->second += increment.by;
    }
  }
  const std::vector<std::pair<std::string, long long>>& totals() const { return totals_; }

 private:
  std::string planner_;
  std::vector<std::pair<std::string, long long>> totals_;
};

// A continuous robot's jerk and angular effort (RunRecord::mean_abs_jerk and
// angular_effort), kept move by move.
class MotionMeter {
 public:
  // One completed move from `from` along path under command.
  void AddMove(const Vec2& from, const Arc& path, const MoveCommand& command, RobotModel model, RunRecord* record) {
    // The third difference of the centre: this tick's displacement minus
    // twice the last one plus the one before (zero while it stood).
    const Vec2 step = path.At(1.0) - from;
    jerk_sum_ += (step - 2.0 * steps_[0] + steps_[1]).norm();
    steps_[1] = steps_[0];
    steps_[0] = step;
    ++moves_;
    record->mean_abs_jerk = jerk_sum_ / moves_;
    if (model == RobotModel::kUnicycle) {
      record->angular_effort += std::abs(command.omega);
    } else if (step.squaredNorm() > 0.0) {
      // The velocity's direction turns between moving ticks; a stop keeps it.
      const double direction = std::atan2(step.y(), step.x());
      if (has_direction_) record->angular_effort += std::abs(WrapAngle(direction - direction_));
      direction_ = direction;
      has_direction_ = true;
    }
  }

 private:
  Vec2 steps_[2] = {Vec2::Zero(), Vec2::Zero()};  // the last two displacements
  double jerk_sum_ = 0.0;
  int moves_ = 0;
  double direction_ = 0.0;
  bool has_direction_ = false;
};

}  // namespace

struct Simulation::State {
  State(std::shared_ptr<const Model> m, const PlannerDef& p, int run_index, std::shared_ptr<ObstacleCourse> shared)
      : model(std::move(m)),
        world(model->world()),
        planner(p),
        course(shared ? std::move(shared) : std::make_shared<ObstacleCourse>(world, run_index)),
        grid(model->static_grid()),
        robot(StartingRobot(world.robot)) {}

  std::shared_ptr<const Model> model;  // what no run changes
  const WorldDef& world;               // model's
  const PlannerDef planner;
  // The run's obstacles, the same for every planner: its own, or one the
  // run's planners share (SharedCourse).
  std::shared_ptr<ObstacleCourse> course;
  PlanningGrid grid;
  RobotState robot;
  // A holonomic robot's heading for traces and frames (BodySample::heading):
  // its last velocity's direction, towards the goal before it moves.
  double holonomic_heading = 0.0;
  RunRecord record;
  MotionMeter motion;  // continuous robots
  int tick = 0;
  bool done = false;
  std::vector<ObstacleState> before, after;
  std::vector<SensedObstacle> sensed;
  ObstacleSensor sensor{world, planner};  // robot.sensor with the planner's range

  void Finish(Outcome outcome) {
    done = true;
    record.outcome = outcome;
    record.crashed = outcome == Outcome::kCrashed ? 1 : 0;
    record.iterations = record.moves + (outcome == Outcome::kReached ? 2 : 1);
  }

  // Ends the run invalid before anything moves: a command outside the
  // robot's limits (problem says which), in every build. The tick counts
  // in ticks, as a crashing one does, and in neither moves nor distance;
  // its samples are the start of the tick, the robot standing at position.
  void EndInvalid(const std::string& problem, const Vec2& position, double heading,
                  std::vector<BodySample>* samples) {
    if (samples != nullptr) {
      samples->clear();
      AppendSamples(0, position, Vec2::Zero(), robot.radius, before, samples, heading);
    }
    record.message = InvalidCommandMessage(record, tick, problem);
    record.ticks = tick + 1;
    tick = tick + 1;
    Finish(Outcome::kInvalid);
  }

  // Where the robot is at t in [0, 1] of the tick being played.
  struct RobotAt {
    Vec2 position, velocity;
    double heading = 0.0;
  };

  // Plays the tick once the robot's motion over it is fixed, for either
  // kind of robot: the obstacles follow their course substep by substep,
  // sweep(s, from, to, contact) sweeps the robot's piece of substep s
  // against an obstacle moving from `from` to `to` (SweptContact), and wall
  // is the whole move's first contact with a static cell or the border.
  // Records clearance, discomfort and the tick; the first contact ends the
  // run crashed (returns false), else the move counts (returns true).
  // robot_at(t) gives the robot's samples (when samples is not null) and
  // its motion for agents that see it.
  template <typename SweepPiece, typename RobotAtFn>
  bool PlaySubsteps(const SweptHit& wall, const SweepPiece& sweep, const RobotAtFn& robot_at,
                    std::vector<BodySample>* samples) {
    const int substeps = world.physics.substeps;
    const RobotAt start = robot_at(0.0);
    if (samples != nullptr) {
      samples->clear();
      AppendSamples(0, start.position, start.velocity, robot.radius, before, samples, start.heading);
    }
    course->SetRobotMotion(tick, start.position, start.velocity, robot.radius);  // agents that see it
    double first_contact = -1.0;  // ticks since the run began
    double tick_min_distance = std::numeric_limits<double>::infinity();
    for (int s = 0; s < substeps; ++s) {
      double substep_contact = 2.0;  // fraction of the tick; > 1 means none
      int substep_hit = RunRecord::kHitNone;
      course->StatesAt(tick * substeps + s + 1, &after);
      double substep_min_distance = std::numeric_limits<double>::infinity();
      for (size_t i = 0; i < after.size() && first_contact < 0.0; ++i) {
        const double contact = after[i].radius + robot.radius;
        const SweptContact c = sweep(s, before[i].position, after[i].position, contact);
        substep_min_distance = std::min(substep_min_distance, c.min_distance - contact);
        if (c.hit && (s + c.time) / substeps < substep_contact) {
          substep_contact = (s + c.time) / substeps;
          substep_hit = static_cast<int>(i);
        }
      }
      if (wall.hit && wall.time <= double(s + 1) / substeps && wall.time < substep_contact) {
        substep_contact = wall.time;
        substep_hit = RunRecord::kHitStatic;
      }
      if (first_contact < 0.0) {
        record.min_clearance = std::min(record.min_clearance, substep_min_distance);
        tick_min_distance = std::min(tick_min_distance, substep_min_distance);
        if (substep_contact <= 1.0) {
          first_contact = tick + substep_contact;
          record.hit = substep_hit;
        }
      }
      if (samples != nullptr) {
        const RobotAt end = robot_at(double(s + 1) / substeps);
        AppendSamples(s + 1, end.position, end.velocity, robot.radius, after, samples, end.heading);
      }
      std::swap(before, after);
    }
    course->ForgetBefore((tick + 1) * substeps);
    CountDiscomfort(world, tick_min_distance, &record);
    record.ticks = tick + 1;
    tick = tick + 1;
    if (first_contact >= 0.0) {
      // The crashing move counts in neither moves nor distance.
      record.crash_time = first_contact;
      // The disks touch at an obstacle contact; after a static one the
      // clearance stands as measured (to the end of the crashing substep).
      if (record.hit != RunRecord::kHitStatic) record.min_clearance = 0.0;
      Finish(Outcome::kCrashed);
      return false;
    }
    ++record.moves;
    return true;
  }
};

Simulation::Simulation(const WorldDef& world, const PlannerDef& planner, int run_index)
    : Simulation(Model::Compile(world, /*space_time=*/false), planner, run_index) {}

Simulation::Simulation(std::shared_ptr<const Model> model, const PlannerDef& planner, int run_index,
                       std::shared_ptr<ObstacleCourse> course) {
  Start(std::move(model), planner, run_index, std::move(course));
}

void Simulation::Reset(int run_index) {
  std::shared_ptr<const Model> model = state_->model;
  const PlannerDef planner = state_->planner;
  Start(std::move(model), planner, run_index, nullptr);
}

void Simulation::Start(std::shared_ptr<const Model> model, const PlannerDef& planner, int run_index,
                       std::shared_ptr<ObstacleCourse> course) {
  state_ = std::make_unique<State>(std::move(model), planner, run_index, std::move(course));
  State& st = *state_;
  const WorldDef& world = st.world;
  st.record.world = world.name;
  st.record.planner = planner.name;
  st.record.run = run_index;
  st.record.seed = RunSeed(world.seed, static_cast<std::uint64_t>(run_index));
  if (world.obstacles.IsCrowd()) st.record.counters.emplace_back(kDiscomfortCounter, 0);
  st.record.has_motion = world.robot.kinematics.continuous();
  const Vec2 to_goal = CellCentre(world.robot.goal) - st.robot.position;
  st.holonomic_heading = std::atan2(to_goal.y(), to_goal.x());
  if (AtGoal(world, st.robot))
    st.Finish(Outcome::kReached);
  else if (world.max_ticks <= 0)
    st.Finish(Outcome::kTimeout);
  Sense();
}

Simulation::~Simulation() = default;

const WorldDef& Simulation::world() const { return state_->world; }
const PlannerDef& Simulation::planner() const { return state_->planner; }
bool Simulation::done() const { return state_->done; }
int Simulation::tick() const { return state_->tick; }
const RobotState& Simulation::robot() const { return state_->robot; }
Cell Simulation::goal() const { return state_->world.robot.goal; }
const std::vector<SensedObstacle>& Simulation::sensed() const { return state_->sensed; }
const std::vector<double>& Simulation::scan() const { return state_->sensor.delayed_ranges(); }
SensorView Simulation::sensor_view() const {
  const ObstacleSensor& sensor = state_->sensor;
  SensorView view;
  const SensorDef& def = sensor.sensor();
  view.type = def.type;
  view.exact = def.type == SensorType::kDisk && def.noise_position == 0.0 && def.noise_velocity == 0.0 &&
               def.dropout == 0.0 && def.latency == 0;
  view.centre = sensor.pose().centre;
  view.heading = sensor.pose().heading;
  view.half_angle = sensor.pose().half_angle;
  view.range = sensor.pose().range;
  if (view.type == SensorType::kLidar) {
    view.first_angle = sensor.scan().first_angle;
    view.spacing = sensor.scan().spacing;
    view.ranges = &sensor.scan().ranges;
    view.foreground = &sensor.scan().foreground;
  }
  view.sensed = &state_->sensed;
  return view;
}
const PlanningGrid& Simulation::grid() const { return state_->grid; }
const RunRecord& Simulation::record() const { return state_->record; }
const Model& Simulation::model() const { return *state_->model; }
RunContext Simulation::run_context() {
  return RunContext{&state_->world, state_->record.run, state_->course.get(), state_->model.get()};
}

void Simulation::Sense() {
  State& st = *state_;
  if (st.done) return;
  // Sense: the obstacles at the start of the tick.
  st.course->StatesAt(st.tick * st.course->substeps(), &st.before);
  st.sensor.Sense(st.record.seed, st.tick, st.robot, st.before, &st.sensed);
  // Rasterize: static cells, then the sensed obstacles with their margins.
  // Only last tick's marks are cleared: a full reset costs O(cells).
  st.grid.ClearObstacles();
  RasterizeObstacles(st.sensed, st.world.robot.radius + st.planner.sensing.safety_margin, &st.grid);
}

std::string Simulation::CommandProblem(const MoveCommand& command) const {
  const RobotState& robot = state_->robot;
  if (robot.kinematics.continuous()) return ContinuousCommandProblem(robot, command);
  if (WithinLimits(command, robot.max_speed)) return "";
  return "(" + std::to_string(command.vx) + ", " + std::to_string(command.vy) + "), outside the robot's max_speed " +
         std::to_string(robot.max_speed);
}

MoveCommand Simulation::ReachableCommand(const MoveCommand& wanted) const {
  return dynav::ReachableCommand(state_->robot, wanted);
}

bool Simulation::Step(MoveCommand command) {
  Advance(command);
  Sense();
  return state_->done;
}

void Simulation::Advance(MoveCommand command, std::vector<BodySample>* samples) {
  State& st = *state_;
  assert(!st.done);
  if (st.robot.kinematics.continuous()) {
    AdvanceContinuous(command, samples);
    return;
  }
  const WorldDef& world = st.world;
  const ArenaDef& arena = world.arena;
  RobotState& robot = st.robot;
  const int substeps = world.physics.substeps;
  const Vec2 p = CellCentre(robot.cell);
  const Vec2 v(command.vx, command.vy);
  if (!WithinLimits(command, robot.max_speed)) {
    st.EndInvalid(CommandProblem(command), p, 0.0, samples);
    return;
  }

  // Act and collide: the robot moves from p to p + v while the obstacles
  // follow their course; each substep is swept exactly against every
  // obstacle, and the whole move against the static cells and the border.
  const SweptHit wall = SweepDiskStatic(p, p + v, robot.radius, arena.width, arena.height,
                                        [&arena](int x, int y) { return arena.IsBlocked(Cell{x, y}); });
  const auto sweep = [&](int s, const Vec2& from, const Vec2& to, double contact) {
    return SweepCircles(p + v * (double(s) / substeps), p + v * (double(s + 1) / substeps), from, to, contact);
  };
  const auto robot_at = [&](double t) { return State::RobotAt{p + v * t, v, 0.0}; };
  if (!st.PlaySubsteps(wall, sweep, robot_at, samples)) return;
  st.record.distance += v.norm();
  robot.cell = Cell{robot.cell.x + command.vx, robot.cell.y + command.vy};
  if (AtGoal(world, robot.cell))
    st.Finish(Outcome::kReached);
  else if (st.tick >= world.max_ticks)
    st.Finish(Outcome::kTimeout);
}

// Advance for a holonomic or unicycle robot: the same pipeline as the grid
// robot's, along the model's exact path (an arc for a turning unicycle),
// swept per substep against each obstacle and over the tick against static
// cells and the border.
void Simulation::AdvanceContinuous(const MoveCommand& command, std::vector<BodySample>* samples) {
  State& st = *state_;
  const WorldDef& world = st.world;
  const ArenaDef& arena = world.arena;
  RobotState& robot = st.robot;
  const int substeps = world.physics.substeps;
  const bool unicycle = robot.kinematics.model == RobotModel::kUnicycle;
  if (const std::string problem = ContinuousCommandProblem(robot, command); !problem.empty()) {
    st.EndInvalid(problem, robot.position, unicycle ? robot.heading : st.holonomic_heading, samples);
    return;
  }
  const Arc path = ContinuousPath(robot, command);
  const SweptHit wall = SweepArcStatic(path, robot.radius, arena.width, arena.height,
                                       [&arena](int x, int y) { return arena.IsBlocked(Cell{x, y}); });
  const auto sweep = [&](int s, const Vec2& from, const Vec2& to, double contact) {
    return SweepArcCircle(path.Piece(double(s) / substeps, double(s + 1) / substeps), from, to, contact);
  };
  // The heading along the path (a standing holonomic robot keeps its own).
  const auto robot_at = [&](double t) {
    const double heading = unicycle ? WrapAngle(path.HeadingAt(t)) : path.speed > 0.0 ? path.heading
                                                                                      : st.holonomic_heading;
    return State::RobotAt{path.At(t), path.VelocityAt(t), heading};
  };
  if (!st.PlaySubsteps(wall, sweep, robot_at, samples)) return;
  st.record.distance += std::abs(path.speed);  // the arc's length
  st.motion.AddMove(robot.position, path, command, robot.kinematics.model, &st.record);
  if (path.speed > 0.0) st.holonomic_heading = path.heading;
  FinishContinuousMove(path, command, &robot);
  if (AtGoal(world, robot))
    st.Finish(Outcome::kReached);
  else if (st.tick >= world.max_ticks)
    st.Finish(Outcome::kTimeout);
}

RunRecord SimulateRun(const WorldDef& world, const PlannerDef& planner_def, Planner* planner,
                      int run_index, RunObserver* observer) {
  return SimulateRun(Model::Compile(world, /*space_time=*/false), planner_def, planner, run_index, observer);
}

RunRecord SimulateRun(std::shared_ptr<const Model> model, const PlannerDef& planner_def, Planner* planner,
                      int run_index, RunObserver* observer, std::shared_ptr<ObstacleCourse> course) {
  Simulation sim(std::move(model), planner_def, run_index, std::move(course));
  planner->StartRun(sim.run_context());
  CostLayer cost(sim.grid().size());
  std::vector<BodySample> samples;
  PlanTimer timer;
  RunCounters counters(planner_def);
  while (!sim.done()) {
    const auto plan_start = std::chrono::steady_clock::now();
    const PlanOutput plan = planner->Plan(sim.grid(), sim.robot(), sim.sensed(), sim.goal(), &cost);
    timer.Add(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - plan_start).count());
    counters.Add(plan.diagnostics.counters);
    const Cell robot_cell = sim.robot().cell;
    sim.Advance(plan.command, observer != nullptr ? &samples : nullptr);
    if (observer != nullptr) {
      TickView view;
      view.tick = sim.tick() - 1;
      view.robot_cell = robot_cell;
      view.plan = &plan;
      view.grid = &sim.grid();
      view.cost = &cost;
      view.samples = &samples;
      view.robot_heading = sim.robot().kinematics.continuous();
      const SensorView sensor = sim.sensor_view();
      view.sensor = &sensor;
      observer->OnTick(view);
    }
    sim.Sense();
  }
  RunRecord record = sim.record();
  // After the simulation's own (a crowd's discomfort_ticks), the planner's.
  for (const auto& total : counters.totals()) record.counters.push_back(total);
  if (timer.count > 0) {
    record.plan_us_mean = timer.total_us / timer.count;
    record.plan_us_max = timer.max_us;
  }
  if (observer != nullptr) observer->OnRunEnd(record);
  return record;
}

RunRecord SimulateRun(const WorldDef& world, const PlannerDef& planner_def, int run_index,
                      RunObserver* observer, const PlannerFactory& factory) {
  return SimulateRun(Model::Compile(world, /*space_time=*/false), planner_def, run_index, observer, factory);
}

RunRecord SimulateRun(std::shared_ptr<const Model> model, const PlannerDef& planner_def, int run_index,
                      RunObserver* observer, const PlannerFactory& factory, std::shared_ptr<ObstacleCourse> course) {
  std::unique_ptr<Planner> planner = factory ? factory(planner_def) : CreatePlanner(planner_def);
  return SimulateRun(std::move(model), planner_def, planner.get(), run_index, observer, std::move(course));
}

}  // namespace dynav
