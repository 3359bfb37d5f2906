#include "env_frame.h"

#include "dynav/frame_recorder.h"

namespace dynav_python {

void EnvFrame::Start(const dynav::WorldDef& world, const dynav::PlannerDef& planner, int run) {
  frame_ = dynav::StartingFrame(world, planner, run);
  for (const dynav::ObstacleSpec& o : dynav::PlaceObstacles(world, run)) {
    dynav::FrameObstacle f;
    f.position = o.position;
    f.radius = o.radius;
    frame_.obstacles.push_back(f);
  }
}

void EnvFrame::Update(const std::vector<dynav::BodySample>& samples, const dynav::Simulation& sim) {
  int last = 0;
  for (const dynav::BodySample& b : samples) last = std::max(last, b.substep);
  for (const dynav::BodySample& b : samples) {
    if (b.substep != last) continue;
    if (b.is_robot) {
      frame_.robot_position = b.position;  // at the end of the tick, or at the crash
      frame_.robot_heading = b.heading;    // a continuous robot's (frame_.robot_heading_shown)
      continue;
    }
    if (b.id < 0 || b.id >= static_cast<int>(frame_.obstacles.size())) continue;
    dynav::FrameObstacle& o = frame_.obstacles[static_cast<std::size_t>(b.id)];
    o.trail.push_back(o.position);
    if (o.trail.size() > static_cast<std::size_t>(kTrailLength)) o.trail.erase(o.trail.begin());
    o.position = b.position;
  }
  if (!sim.done() || sim.record().outcome != dynav::Outcome::kCrashed)
    frame_.robot_position = dynav::CellCentre(sim.robot().cell);
  if (frame_.robot_path.back() != frame_.robot_position) frame_.robot_path.push_back(frame_.robot_position);
  frame_.tick = sim.tick();
  frame_.outcome = sim.done() ? dynav::OutcomeName(sim.record().outcome) : "running";
}

}  // namespace dynav_python
