// Rays against disks and axis-aligned boxes: where a ray from a point first
// enters a shape (the sensor's visibility tests, src/sim/sensor.cc).
#pragma once

#include "dynav/geometry.h"

namespace dynav {

struct RayEntry {
  bool hit = false;
  double distance = 0.0;  // from the ray's origin to the first point inside (valid when hit)
};

// The ray origin + s * direction (direction of length 1, s >= 0) against the
// open disk |x - centre| < radius: the smallest s at which the ray's closure
// meets the disk's interior, 0 when the origin lies inside. A tangent ray
// meets no interior point: no hit.
RayEntry RayDiskEntry(const Vec2& origin, const Vec2& direction, const Vec2& centre, double radius);

// The same ray, up to max_distance, against the closed box [lo, hi]: the
// smallest s in [0, max_distance] at which it reaches the box. A ray along
// an edge or through a corner reaches it there.
RayEntry RayBoxEntry(const Vec2& origin, const Vec2& direction, double max_distance, const Vec2& lo,
                     const Vec2& hi);

}  // namespace dynav
