// Exact contact test between two disks that each move in a straight line
// over one substep (Box2D integrates positions linearly within a step, so
// this is the motion between two sampled states).
#pragma once

#include "dynav/geometry.h"

namespace dynav {

struct SweptContact {
  bool hit = false;           // centre distance < contact_distance at some t
  double time = 1.0;          // first such t in [0, 1] (valid when hit)
  double min_distance = 0.0;  // smallest centre distance over t in [0, 1]
};

// Disk A moves from a0 to a1 and disk B from b0 to b1 while t goes 0 -> 1.
// They touch when their centre distance is below contact_distance (the sum of
// the radii).
SweptContact SweepCircles(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1,
                          double contact_distance);

}  // namespace dynav
