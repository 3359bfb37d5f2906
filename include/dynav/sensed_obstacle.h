// An obstacle as the robot senses it at the start of a tick: what the Sense
// step hands planners and what the rasterizer marks in the planning grid.
#pragma once

#include "dynav/geometry.h"

namespace dynav {

struct SensedObstacle {
  int id = 0;                    // obstacle index in the world
  Vec2 position = Vec2::Zero();  // centre
  Vec2 velocity = Vec2::Zero();  // units per tick
  double radius = 0.0;
};

}  // namespace dynav
