// What an Env's render() draws: the FrameSnapshot of a run's current state,
// kept up to date tick by tick from the bodies Simulation::Advance reports
// (the Simulation itself shows only the sensed obstacles).
#pragma once

#include <vector>

#include "dynav/frame.h"
#include "dynav/simulation.h"

namespace dynav_python {

class EnvFrame {
 public:
  // Obstacle trails keep this many recent centres, as dynav render's.
  static constexpr int kTrailLength = 40;

  // The state of run `run` before its first tick.
  void Start(const dynav::WorldDef& world, const dynav::PlannerDef& planner, int run);
  // After a tick: samples as Advance filled them, sim as it is now.
  void Update(const std::vector<dynav::BodySample>& samples, const dynav::Simulation& sim);
  const dynav::FrameSnapshot& snapshot() const { return frame_; }

 private:
  dynav::FrameSnapshot frame_;
};

}  // namespace dynav_python
