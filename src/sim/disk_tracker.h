// The lidar's obstacles over time (docs/MODEL.md, "The lidar's estimate"):
// each tick's estimated disks matched to the previous tick's, which gives
// them an id that lasts and a velocity.
#pragma once

#include <vector>

#include "dynav/sensed_obstacle.h"
#include "sim/disk_estimate.h"

namespace dynav {

class DiskTracker {
 public:
  // gate: the farthest an obstacle's estimated centre may move in one tick
  // and still be the same obstacle.
  explicit DiskTracker(double gate) : gate_(gate) {}

  // Matches the estimates of tick to those of the tick before (closest
  // pairs first, centres closer than the gate): a matched estimate keeps
  // its track's id and gets the velocity between the two centres, per
  // tick; any other starts a track (a new id) at velocity 0. Updating one
  // tick twice replaces its estimates.
  void Update(int tick, const std::vector<DiskEstimate>& disks, std::vector<SensedObstacle>* tracked);

 private:
  double gate_;
  int next_id_ = 0;
  int tick_ = -1;
  std::vector<SensedObstacle> previous_;  // the tick before tick_
  int previous_tick_ = -1;
  int previous_next_id_ = 0;  // next_id_ before tick_'s update
  std::vector<SensedObstacle> current_;   // tick_'s
};

}  // namespace dynav
