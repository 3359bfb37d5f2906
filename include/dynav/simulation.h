// Simulating one run of one planner in a world (SPEC section 2).
#pragma once

#include <cstdint>
#include <vector>

#include "dynav/cost_layer.h"
#include "dynav/planner.h"
#include "dynav/planning_grid.h"
#include "dynav/run_record.h"
#include "dynav/world_def.h"

namespace dynav {

// One body at one instant of a tick: substep 0 is the start of the tick,
// substep s the end of the s-th Box2D step.
struct BodySample {
  int substep = 0;
  bool is_robot = false;
  int id = 0;  // obstacle index; 0 for the robot
  Vec2 position = Vec2::Zero();
  Vec2 velocity = Vec2::Zero();  // units per tick
  double radius = 0.0;
};

// What one tick did, shown to a RunObserver once the tick is over. The
// pointers are valid only during the call.
struct TickView {
  int tick = 0;
  Cell robot_cell;  // at the start of the tick
  const PlanOutput* plan = nullptr;
  const PlanningGrid* grid = nullptr;
  const CostLayer* cost = nullptr;
  // Robot then obstacles, for substeps 0..substeps.
  const std::vector<BodySample>* samples = nullptr;
};

// Watches a run tick by tick (traces, frames). Runs without one pay nothing.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void OnTick(const TickView& view) = 0;
  virtual void OnRunEnd(const RunRecord& /*record*/) {}
};

// The initial obstacles of run run_index: the world's explicit list, or
// random placement seeded by RunSeed(world.seed, run_index) (SPEC section 1).
// Throws InputError when random placement finds no room.
std::vector<ObstacleSpec> PlaceObstacles(const WorldDef& world, int run_index);

// Simulates run run_index of world with planner until the robot reaches the
// goal, crashes or times out. Every planner meets the same initial world for
// the same run index.
RunRecord SimulateRun(const WorldDef& world, const PlannerDef& planner, int run_index,
                      RunObserver* observer = nullptr);

}  // namespace dynav
