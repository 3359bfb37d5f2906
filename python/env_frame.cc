#include "env_frame.h"

namespace dynav_python {

void EnvFrame::Start(const dynav::WorldDef& world, const dynav::PlannerDef& planner, int run) {
  // every = 0: the recorder hands out only the run's final frame (to frame_);
  // between ticks frame_ is its Current().
  recorder_ = std::make_unique<dynav::FrameRecorder>(world, planner, run, /*every=*/0,
                                                     [this](const dynav::FrameSnapshot& f) { frame_ = f; });
  frame_ = recorder_->Current();
}

void EnvFrame::Update(const dynav::Cell& robot_cell, const dynav::MoveCommand& command,
                      const std::vector<dynav::BodySample>& samples, const dynav::Simulation& sim) {
  dynav::PlanOutput plan;  // what the Env's caller commanded; it planned nothing the frame could show
  plan.command = command;
  dynav::TickView view;
  view.tick = sim.tick() - 1;
  view.robot_cell = robot_cell;
  view.plan = &plan;
  view.samples = &samples;
  view.robot_heading = sim.robot().kinematics.continuous();
  recorder_->OnTick(view);
  if (sim.done())
    recorder_->OnRunEnd(sim.record());
  else
    frame_ = recorder_->Current();
}

}  // namespace dynav_python
