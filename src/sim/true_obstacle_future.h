// The run's true obstacle future for oracle O: the robot is a sensor that
// never moves an obstacle, so a run's obstacles follow one fixed course
// whatever the robot does. It is simulated here once, with the same Box2D
// world and steps as the run itself (src/sim/simulation.cc), as far ahead as
// the search asks.
#pragma once

#include <memory>
#include <vector>

#include "dynav/world_def.h"
#include "plan/obstacle_future.h"

namespace dynav {

class PhysicsWorld;
struct ObstacleState;

class TrueObstacleFuture {
 public:
  // Run run_index of world (its obstacles placed as the run places them).
  TrueObstacleFuture(const WorldDef& world, int run_index);
  ~TrueObstacleFuture();

  // Simulates until the future covers `ticks` ticks.
  void ExtendTo(int ticks);
  const ObstacleFuture& future() const { return future_; }

 private:
  std::unique_ptr<PhysicsWorld> physics_;
  ObstacleFuture future_;
  std::vector<ObstacleState> states_;
  std::vector<Vec2> centres_;
  int substeps_;
};

}  // namespace dynav
