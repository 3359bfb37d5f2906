#include "dynav/frame_recorder.h"

#include <algorithm>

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
  frame.legend_repulsion = planner.type == "astar-apf";
  frame.legend_predicted = planner.type == "predictive";
  frame.run = run;
  frame.outcome = "running";
  frame.robot_position = CellCentre(world.robot.start);
  frame.robot_path = {frame.robot_position};
  return frame;
}

FrameRecorder::FrameRecorder(const WorldDef& world, const PlannerDef& planner, int run, int every,
                             FrameSink sink)
    : frame_(StartingFrame(world, planner, run)),
      every_(every),
      sink_(std::move(sink)),
      substeps_(world.physics.substeps) {}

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

}  // namespace

void FrameRecorder::MoveObstacles(const std::vector<BodySample>& samples, double fraction) {
  int count = 0;
  for (const BodySample& b : samples) count += !b.is_robot && b.substep == 0;
  const bool first = frame_.obstacles.size() != static_cast<size_t>(count);
  frame_.obstacles.resize(static_cast<size_t>(count));
  for (const BodySample& b : samples) {
    if (b.is_robot || b.substep != 0) continue;
    FrameObstacle& o = frame_.obstacles[static_cast<size_t>(b.id)];
    if (!first) o.trail.push_back(o.position);
    if (o.trail.size() > static_cast<size_t>(kTrailLength)) o.trail.erase(o.trail.begin());
    o.position = PositionAt(samples, false, b.id, substeps_, fraction);
    o.radius = b.radius;
    o.on_collision_course = false;
  }
}

void FrameRecorder::OnTick(const TickView& view) {
  MoveObstacles(*view.samples, 0.0);
  frame_.tick = view.tick;
  frame_.robot_position = CellCentre(view.robot_cell);
  frame_.planned_path = view.plan->path;
  if (const auto& repulsion = view.plan->diagnostics.repulsion)
    for (int id : repulsion->collision_course_ids) frame_.obstacles[static_cast<size_t>(id)].on_collision_course = true;
  for (FrameObstacle& o : frame_.obstacles) o.predicted.clear();
  if (const auto& prediction = view.plan->diagnostics.prediction)
    for (const PredictedObstacle& p : prediction->obstacles)
      frame_.obstacles[static_cast<size_t>(p.id)].predicted = p.centres;
  frame_.repulsion_cells.clear();
  for (int index : view.cost->touched()) {
    if (view.cost->Factor(index) != 1.0f) frame_.repulsion_cells.push_back(view.grid->CellOf(index));
  }
  if (every_ > 0 && view.tick % every_ == 0) sink_(frame_);

  // Remember the end of this tick for the next tick or the final frame.
  last_samples_ = *view.samples;
  const MoveCommand c = view.plan->command;
  const Vec2 next = CellCentre(Cell{view.robot_cell.x + c.vx, view.robot_cell.y + c.vy});
  if (frame_.robot_path.empty() || frame_.robot_path.back() != next) frame_.robot_path.push_back(next);
}

void FrameRecorder::OnRunEnd(const RunRecord& record) {
  frame_.outcome = OutcomeName(record.outcome);
  frame_.tick = record.iterations;  // the count the tables print
  frame_.planned_path.clear();
  for (FrameObstacle& o : frame_.obstacles) o.predicted.clear();
  if (!last_samples_.empty()) {
    // The last tick ends at its end, for a crash at the first contact, and
    // for an invalid command at its start (nothing moved).
    const double fraction = record.outcome == Outcome::kCrashed   ? record.crash_time - (record.ticks - 1)
                            : record.outcome == Outcome::kInvalid ? 0.0
                                                                  : 1.0;
    MoveObstacles(last_samples_, fraction);
    frame_.robot_position = PositionAt(last_samples_, true, 0, substeps_, fraction);
    if (IsFailure(record.outcome)) frame_.robot_path.back() = frame_.robot_position;
  }
  sink_(frame_);
}

}  // namespace dynav
