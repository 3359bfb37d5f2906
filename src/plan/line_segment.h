// A line segment, the static geometry of ORCA and the social force model
// (a wall's edge, the border), and the point of it nearest a point.
#pragma once

#include <algorithm>

#include "dynav/geometry.h"

namespace dynav {

struct LineSegment {
  Vec2 a = Vec2::Zero();
  Vec2 b = Vec2::Zero();
};

inline Vec2 NearestOnSegment(const LineSegment& s, const Vec2& p) {
  const Vec2 ab = s.b - s.a;
  const double len2 = ab.squaredNorm();
  if (len2 == 0.0) return s.a;
  return s.a + std::clamp((p - s.a).dot(ab) / len2, 0.0, 1.0) * ab;
}

}  // namespace dynav
