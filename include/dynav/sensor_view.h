// What the robot's sensor did this tick, for frames and embedders: where it
// looked, a lidar's beams, and what the planner got (docs/MODEL.md,
// "Sensing"). Plain values; the pointers live as long as the tick.
#pragma once

#include <cstdint>
#include <vector>

#include "dynav/geometry.h"
#include "dynav/sensed_obstacle.h"
#include "dynav/world_def.h"

namespace dynav {

struct SensorView {
  SensorType type = SensorType::kDisk;
  // The noise-free, undelayed disk sensor (the paper's): the planner gets
  // the truth within range.
  bool exact = true;
  Vec2 centre = Vec2::Zero();
  double heading = 0.0;     // radians
  double half_angle = 0.0;  // radians; pi for a full circle
  double range = 0.0;
  // A lidar's beams as cast this tick (before latency): beam k points at
  // first_angle + k * spacing and returned at ranges[k]; foreground[k] when
  // the return is an obstacle's (nearer than the map's). Empty otherwise.
  double first_angle = 0.0;
  double spacing = 0.0;
  const std::vector<double>* ranges = nullptr;
  const std::vector<std::uint8_t>* foreground = nullptr;
  // What the planner got this tick: estimates, noise, dropout and latency applied.
  const std::vector<SensedObstacle>* sensed = nullptr;
};

}  // namespace dynav
