// What an Env's render() draws: the FrameSnapshot of a run's current state.
// The C++ FrameRecorder that `dynav render` uses builds it, fed tick by tick
// with the bodies Simulation::Advance reports (the Simulation itself shows
// only the sensed obstacles), so an Env's frame is drawn as dynav render's:
// a continuous robot at its pose, a crowd's agents with their goals.
#pragma once

#include <memory>
#include <vector>

#include "dynav/frame.h"
#include "dynav/frame_recorder.h"
#include "dynav/simulation.h"

namespace dynav_python {

class EnvFrame {
 public:
  // The state of run `run` before its first tick.
  void Start(const dynav::WorldDef& world, const dynav::PlannerDef& planner, int run);
  // After a tick played from robot_cell with command: samples as Advance
  // filled them, sim as it is now.
  void Update(const dynav::Cell& robot_cell, const dynav::MoveCommand& command,
              const std::vector<dynav::BodySample>& samples, const dynav::Simulation& sim);
  const dynav::FrameSnapshot& snapshot() const { return frame_; }

 private:
  std::unique_ptr<dynav::FrameRecorder> recorder_;
  dynav::FrameSnapshot frame_;
};

}  // namespace dynav_python
