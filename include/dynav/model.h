// A world compiled once for all of its runs, in the spirit of MuJoCo's
// model/data split: what no run changes (the static planning grid, the
// search's static tables and cost-to-go, the obstacle-free shortest
// distance), computed once and shared, read-only, by every run, thread and
// Python object that plays the world. A run's changing state is a
// Simulation (dynav/simulation.h). docs/EMBEDDING.md, "Model and runs".
#pragma once

#include <memory>

#include "dynav/planning_grid.h"
#include "dynav/world_def.h"

namespace dynav {

class SpaceTimeSearch;  // the plan layer's search over (cell, tick)

class Model {
 public:
  // Compiles world (a copy is kept). Without space_time the search tables
  // are left out (cheap to compile; free_shortest_distance() is then NaN and
  // the planners that search space-time build their own, as before).
  static std::shared_ptr<const Model> Compile(WorldDef world, bool space_time = true);
  ~Model();
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;

  const WorldDef& world() const { return world_; }
  // The arena's static cells, inflated by the robot's radius: every run's
  // planning grid before the obstacles of its first tick are marked.
  const PlanningGrid& static_grid() const { return static_grid_; }
  // The space-time search's static part (its move set's static tests, the
  // goal region and the static cost-to-go), complete; planners copy it
  // rather than build it per run. Null when compiled without it.
  const SpaceTimeSearch* space_time() const { return space_time_.get(); }
  // FreeShortestDistance(world) (dynav/spl.h), for SPL; NaN without space_time.
  double free_shortest_distance() const { return free_shortest_distance_; }

 private:
  explicit Model(WorldDef world);
  WorldDef world_;
  PlanningGrid static_grid_;
  std::unique_ptr<const SpaceTimeSearch> space_time_;
  double free_shortest_distance_;
};

}  // namespace dynav
