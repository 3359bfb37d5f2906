// Exact first contact of a moving disk with axis-aligned boxes: the static
// cells of a map and the region outside the arena (the robot's walls).
#pragma once

#include <algorithm>
#include <cmath>

#include "dynav/geometry.h"

namespace dynav {

struct SweptHit {
  bool hit = false;
  double time = 1.0;  // first contact in [0, 1] (valid when hit)
};

// A disk of radius r >= 0 moves from a to b while t goes 0 -> 1. It overlaps
// the box [lo, hi] when its centre is closer than r to the box (touching is
// not overlapping), i.e. when the centre lies inside the open Minkowski sum of
// box and disk: a rectangle with rounded corners. Returns the earliest such t
// (the instant of contact). lo and hi may be infinite (half-planes, slabs).
SweptHit SweepDiskBox(const Vec2& a, const Vec2& b, double r, const Vec2& lo, const Vec2& hi);

// The same against the outside of the arena [0, width] x [0, height]: the
// disk overlaps the border when any part of it leaves the arena.
SweptHit SweepDiskBorder(const Vec2& a, const Vec2& b, double r, int width, int height);

// The first contact of the moving disk with the border or any cell (x, y) of
// a width x height grid for which is_static(x, y) holds. Only cells within r
// of the segment's bounding box are examined.
template <typename IsStatic>
SweptHit SweepDiskStatic(const Vec2& a, const Vec2& b, double r, int width, int height,
                         IsStatic is_static) {
  SweptHit first = SweepDiskBorder(a, b, r, width, height);
  const auto clamp_x = [&](double v) { return std::clamp(static_cast<int>(std::floor(v)), 0, width - 1); };
  const auto clamp_y = [&](double v) { return std::clamp(static_cast<int>(std::floor(v)), 0, height - 1); };
  const int x0 = clamp_x(std::min(a.x(), b.x()) - r), x1 = clamp_x(std::max(a.x(), b.x()) + r);
  const int y0 = clamp_y(std::min(a.y(), b.y()) - r), y1 = clamp_y(std::max(a.y(), b.y()) + r);
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      if (!is_static(x, y)) continue;
      const SweptHit h = SweepDiskBox(a, b, r, Vec2(x, y), Vec2(x + 1, y + 1));
      if (h.hit && (!first.hit || h.time < first.time)) first = h;
    }
  }
  return first;
}

}  // namespace dynav
