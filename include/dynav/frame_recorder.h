// Building FrameSnapshots from a running simulation (the scene-building half
// of drawing; render/ does the drawing). Needs no GL.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "dynav/frame.h"
#include "dynav/simulation.h"

namespace dynav {

// The frame before run `run`'s first tick: the arena, start, goal, names,
// and the robot at its start; no overlays (the planner has not planned) and no
// obstacles (the caller adds what it has seen).
FrameSnapshot StartingFrame(const WorldDef& world, const PlannerDef& planner, int run);

// Watches a run and hands out a FrameSnapshot for every `every`-th tick (the
// state at the start of that tick, with the plan made in it) and one final
// snapshot when the run ends (the state after its last tick, with the outcome).
class FrameRecorder : public RunObserver {
 public:
  using FrameSink = std::function<void(const FrameSnapshot&)>;

  // every = 0 hands out only the final snapshot.
  FrameRecorder(const WorldDef& world, const PlannerDef& planner, int run, int every,
                FrameSink sink);
  ~FrameRecorder() override;
  FrameRecorder(const FrameRecorder&) = delete;
  FrameRecorder& operator=(const FrameRecorder&) = delete;

  void OnTick(const TickView& view) override;
  void OnRunEnd(const RunRecord& record) override;

  // The run as it stands, for a caller that plays the run itself and draws
  // it between ticks (Python's Env.render): before the first tick, the
  // starting frame with the obstacles (a crowd's agents with their goals)
  // where the run places them; after a tick, where that tick ended. Once
  // the run has ended, OnRunEnd's frame is the one to draw.
  FrameSnapshot Current() const;

  // Obstacle trails keep this many recent centres (one per tick).
  static constexpr int kTrailLength = 40;

 private:
  struct State;  // the frame so far and the last tick's samples (frame_recorder.cc)
  std::unique_ptr<State> state_;
};

}  // namespace dynav
