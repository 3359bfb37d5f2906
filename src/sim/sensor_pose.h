// Where a sensor stands and looks (src/sim/sensor.h, lidar_scan.h).
#pragma once

#include "dynav/geometry.h"

namespace dynav {

// A cone of half-angle half_angle (radians, pi for a full circle) around
// heading (radians, x axis 0, counter-clockwise) reaching range from centre.
struct SensorPose {
  Vec2 centre = Vec2::Zero();
  double heading = 0.0;
  double half_angle = 3.141592653589793;
  double range = 15.0;
};

}  // namespace dynav
