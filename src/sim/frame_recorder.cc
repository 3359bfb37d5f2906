#include "dynav/frame_recorder.h"

#include <algorithm>
#include <cmath>

#include "sim/crowd_placement.h"
#include "world/world_limits.h"

namespace dynav {

FrameSnapshot StartingFrame(const WorldDef& world, const PlannerDef& planner, int run) {
  FrameSnapshot frame;
  frame.width = world.arena.width;
  frame.height = world.arena.height;
  frame.static_cells = world.arena.blocked;
  frame.robot_radius = world.robot.radius;
  frame.start = world.robot.start;
  frame.goal = world.robot.goal;
  frame.scope_radius = world.robot.max_speed;
  frame.world_name = world.name;
  frame.planner_name = planner.name;
  frame.run = run;
  frame.outcome = "running";
  frame.robot_position = CellCentre(world.robot.start);
  frame.robot_path = {frame.robot_position};
  if (world.robot.kinematics.continuous()) {
    // Before the first tick: a unicycle's start heading, else the goal's
    // direction (as the simulation's samples have it).
    const Vec2 to_goal = CellCentre(world.robot.goal) - frame.robot_position;
    frame.robot_heading_shown = true;
    frame.robot_heading = world.robot.kinematics.model == RobotModel::kUnicycle &&
                                  !std::isnan(world.robot.kinematics.heading)
                              ? WrapAngle(world.robot.kinematics.heading)
                              : std::atan2(to_goal.y(), to_goal.x());
  }
  return frame;
}

namespace {

// Where a body is at `fraction` of the tick, interpolating between the
// samples of the substep that contains it.
Vec2 PositionAt(const std::vector<BodySample>& samples, bool is_robot, int id, int substeps,
                double fraction) {
  const double at = std::clamp(fraction, 0.0, 1.0) * substeps;
  const int before = std::min(static_cast<int>(at), substeps - 1);
  Vec2 from = Vec2::Zero(), to = Vec2::Zero();
  for (const BodySample& b : samples) {
    if (b.is_robot != is_robot || b.id != id) continue;
    if (b.substep == before) from = b.position;
    if (b.substep == before + 1) to = b.position;
  }
  return from + (at - before) * (to - from);
}

// The robot's heading at `fraction` of the tick, between its samples as
// PositionAt (a unicycle's heading is linear in time over a substep).
double RobotHeadingAt(const std::vector<BodySample>& samples, int substeps, double fraction) {
  const double at = std::clamp(fraction, 0.0, 1.0) * substeps;
  const int before = std::min(static_cast<int>(at), substeps - 1);
  double from = 0.0, to = 0.0;
  for (const BodySample& b : samples) {
    if (!b.is_robot) continue;
    if (b.substep == before) from = b.heading;
    if (b.substep == before + 1) to = b.heading;
  }
  return WrapAngle(from + (at - before) * WrapAngle(to - from));
}

// The frame's picture of the tick's sensing: nothing for the noise-free
// disk sensor (the paper's), otherwise the field of view, the beams and
// what the planner got.
FrameSensor SensorOfFrame(const SensorView& view) {
  FrameSensor out;
  if (view.exact) return out;
  out.shown = true;
  out.centre = view.centre;
  out.heading = view.heading;
  out.half_angle = view.half_angle;
  out.range = view.range;
  if (view.ranges != nullptr)
    for (size_t k = 0; k < view.ranges->size(); ++k) {
      const double a = view.first_angle + view.spacing * static_cast<double>(k);
      out.beam_ends.push_back(view.centre + (*view.ranges)[k] * Vec2(std::cos(a), std::sin(a)));
      out.beam_foreground.push_back((*view.foreground)[k]);
    }
  if (view.sensed != nullptr)
    for (const SensedObstacle& s : *view.sensed) out.estimates.push_back(OverlayDisk{s.position, s.radius});
  return out;
}

}  // namespace

struct FrameRecorder::State {
  FrameSnapshot frame;
  int every;
  FrameSink sink;
  std::vector<BodySample> last_samples;
  int substeps;
  bool continuous;  // a holonomic or unicycle robot: its path is its samples
  // A crowd's agents (their starts and first goals) and the goal each heads
  // for now; both empty for ballistic obstacles.
  std::vector<AgentSpec> agents;
  std::vector<Vec2> goals;
  CrowdDef crowd;
  // The obstacles before the first tick (Current's; OnTick's samples
  // replace them).
  std::vector<FrameObstacle> starting_obstacles;

  // Moves the obstacles to where they are at `fraction` of the tick whose
  // samples are given (linear within a substep), extending their trails.
  void MoveObstacles(const std::vector<BodySample>& samples, double fraction);
  // Moves the obstacles and the robot to `fraction` of the last tick played
  // (last_samples): where the run stands after it, or where it ended.
  void EndAt(double fraction);
  // Turns the goals of agents that arrived at a sample of substeps
  // [first, last] round, as the crowd does under on_arrival new-goal
  // (CrowdSteering::Observe); under stop the goal stays.
  void UpdateGoals(const std::vector<BodySample>& samples, int first, int last);
};

FrameRecorder::FrameRecorder(const WorldDef& world, const PlannerDef& planner, int run, int every,
                             FrameSink sink)
    : state_(new State{StartingFrame(world, planner, run), every, std::move(sink), {},
                       world.physics.substeps, world.robot.kinematics.continuous(), {}, {}, {}, {}}) {
  if (!world.obstacles.IsCrowd()) {
    for (const ObstacleSpec& o : PlaceObstacles(world, run))
      state_->starting_obstacles.push_back(FrameObstacle{o.position, o.radius, {}, false, Vec2::Zero()});
    return;
  }
  // The agents the run's course places: a function of (world, seed, run).
  state_->agents = PlaceAgents(world, run);
  for (const AgentSpec& agent : state_->agents) {
    state_->goals.push_back(agent.goal);
    state_->starting_obstacles.push_back(FrameObstacle{agent.start, agent.radius, {}, true, agent.goal});
  }
  state_->crowd = world.obstacles.crowd;
}

FrameRecorder::~FrameRecorder() = default;

void FrameRecorder::State::MoveObstacles(const std::vector<BodySample>& samples, double fraction) {
  int count = 0;
  for (const BodySample& b : samples) count += !b.is_robot && b.substep == 0;
  const bool first = frame.obstacles.size() != static_cast<size_t>(count);
  frame.obstacles.resize(static_cast<size_t>(count));
  for (const BodySample& b : samples) {
    if (b.is_robot || b.substep != 0) continue;
    FrameObstacle& o = frame.obstacles[static_cast<size_t>(b.id)];
    if (!first) o.trail.push_back(o.position);
    if (o.trail.size() > static_cast<size_t>(FrameRecorder::kTrailLength)) o.trail.erase(o.trail.begin());
    o.position = PositionAt(samples, false, b.id, substeps, fraction);
    o.radius = b.radius;
    o.has_goal = static_cast<size_t>(b.id) < goals.size();
    if (o.has_goal) o.goal = goals[static_cast<size_t>(b.id)];
  }
}

void FrameRecorder::State::EndAt(double fraction) {
  MoveObstacles(last_samples, fraction);
  frame.robot_position = PositionAt(last_samples, true, 0, substeps, fraction);
  if (continuous) frame.robot_heading = RobotHeadingAt(last_samples, substeps, fraction);
}

void FrameRecorder::State::UpdateGoals(const std::vector<BodySample>& samples, int first, int last) {
  if (crowd.on_arrival != ArrivalRule::kNewGoal) return;
  for (const BodySample& b : samples) {
    if (b.is_robot || b.substep < first || b.substep > last) continue;
    const size_t i = static_cast<size_t>(b.id);
    if (i >= goals.size() || (goals[i] - b.position).norm() >= ArrivalDistance(crowd, b.radius)) continue;
    goals[i] = goals[i] == agents[i].goal ? agents[i].start : agents[i].goal;
  }
}

void FrameRecorder::OnTick(const TickView& view) {
  State& s = *state_;
  // The tick's start is the last tick's end: an agent that arrived there
  // has turned round already (its second look changes nothing).
  s.UpdateGoals(*view.samples, 0, 0);
  s.MoveObstacles(*view.samples, 0.0);
  s.frame.tick = view.tick;
  s.frame.robot_position = CellCentre(view.robot_cell);
  if (s.continuous)
    for (const BodySample& b : *view.samples)
      if (b.is_robot && b.substep == 0) {
        s.frame.robot_position = b.position;
        s.frame.robot_heading = b.heading;
      }
  s.frame.planned_path = view.plan->path;
  s.frame.overlays = view.plan->diagnostics.overlays;
  if (view.sensor != nullptr) s.frame.sensor = SensorOfFrame(*view.sensor);
  if (s.every > 0 && view.tick % s.every == 0) s.sink(s.frame);

  // Remember the end of this tick for the next tick or the final frame.
  s.UpdateGoals(*view.samples, 1, s.substeps);
  s.last_samples = *view.samples;
  if (s.continuous) {
    // The robot where it was at each substep's end: a turning unicycle's
    // arc shows as its chords.
    for (const BodySample& b : *view.samples)
      if (b.is_robot && b.substep > 0 && s.frame.robot_path.back() != b.position) s.frame.robot_path.push_back(b.position);
    return;
  }
  const MoveCommand c = view.plan->command;
  const Vec2 next = CellCentre(Cell{view.robot_cell.x + c.vx, view.robot_cell.y + c.vy});
  if (s.frame.robot_path.empty() || s.frame.robot_path.back() != next) s.frame.robot_path.push_back(next);
}

void FrameRecorder::OnRunEnd(const RunRecord& record) {
  State& s = *state_;
  s.frame.outcome = OutcomeName(record.outcome);
  s.frame.tick = record.iterations;  // the count the tables print
  s.frame.planned_path.clear();
  for (Overlay& overlay : s.frame.overlays) overlay = Overlay{overlay.label, overlay.kind};
  s.frame.sensor = FrameSensor{};
  if (!s.last_samples.empty()) {
    // The last tick ends at its end, for a crash at the first contact, and
    // for an invalid command at its start (nothing moved).
    const double fraction = record.outcome == Outcome::kCrashed   ? record.crash_time - (record.ticks - 1)
                            : record.outcome == Outcome::kInvalid ? 0.0
                                                                  : 1.0;
    s.EndAt(fraction);
    if (IsFailure(record.outcome)) s.frame.robot_path.back() = s.frame.robot_position;
  }
  s.sink(s.frame);
}

FrameSnapshot FrameRecorder::Current() const {
  State now = *state_;
  if (now.last_samples.empty()) {
    now.frame.obstacles = now.starting_obstacles;
  } else {
    now.EndAt(1.0);
    now.frame.planned_path.clear();
  }
  return now.frame;
}

}  // namespace dynav
