// The robot's motion model (robot.model in a world file) and its limits.
// The grid robot is the paper's; holonomic and unicycle robots move
// continuously (docs/MODEL.md, "Continuous robots").
#pragma once

#include <cmath>
#include <limits>

namespace dynav {

enum class RobotModel {
  kGrid,       // integer velocity, cell centre to cell centre (paper eqs. 1-2)
  kHolonomic,  // any velocity vector, held over the tick
  kUnicycle,   // differential drive: (speed, turn rate) held over the tick
};

// The model's name in a world file (robot.model).
inline const char* RobotModelName(RobotModel model) {
  switch (model) {
    case RobotModel::kHolonomic: return "holonomic";
    case RobotModel::kUnicycle: return "unicycle";
    case RobotModel::kGrid: break;
  }
  return "grid";
}

// Limits of a continuous robot; the grid robot reads none of them (its
// limit is RobotDef::max_speed, cells per axis).
struct KinematicsDef {
  RobotModel model = RobotModel::kGrid;
  double max_speed = 1.0;  // units per tick: the velocity's norm (holonomic), |v| (unicycle)
  double max_accel = 0.5;  // units per tick per tick: norm of the velocity's change (holonomic), |dv| (unicycle)
  double max_omega = 1.0;  // unicycle: |omega|, radians per tick, at most pi
  double max_alpha = 0.5;  // unicycle: |d omega|, radians per tick per tick
  // Unicycle: the heading at the start, radians from +x; NaN points it at
  // the goal.
  double heading = std::numeric_limits<double>::quiet_NaN();

  bool continuous() const { return model != RobotModel::kGrid; }
};

}  // namespace dynav
