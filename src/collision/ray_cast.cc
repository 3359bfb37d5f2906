#include "collision/ray_cast.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace dynav {

RayEntry RayDiskEntry(const Vec2& origin, const Vec2& direction, const Vec2& centre, double radius) {
  // |origin + s u - centre|^2 = r^2: s^2 - 2 b s + c = 0 with b = u.(centre -
  // origin), c = |centre - origin|^2 - r^2; the roots are b -+ sqrt(b^2 - c).
  const Vec2 to_centre = centre - origin;
  const double c = to_centre.squaredNorm() - radius * radius;
  if (c < 0.0) return RayEntry{true, 0.0};
  const double b = direction.dot(to_centre);
  const double disc = b * b - c;
  if (b <= 0.0 || disc <= 0.0) return RayEntry{};  // behind the origin, or missed or tangent
  // The smaller root, cancellation-free: c / (b + sqrt(disc)).
  return RayEntry{true, c / (b + std::sqrt(disc))};
}

RayEntry RayBoxEntry(const Vec2& origin, const Vec2& direction, double max_distance, const Vec2& lo,
                     const Vec2& hi) {
  // Per axis the closed slab holds a closed interval of s; the ray is in
  // the box on their intersection, which must meet [0, max_distance].
  double enter = 0.0, leave = max_distance;
  for (int axis = 0; axis < 2; ++axis) {
    const double p = origin[axis], d = direction[axis];
    if (d == 0.0) {
      if (p < lo[axis] || p > hi[axis]) return RayEntry{};
      continue;
    }
    double s0 = (lo[axis] - p) / d, s1 = (hi[axis] - p) / d;
    if (s0 > s1) std::swap(s0, s1);
    enter = std::max(enter, s0);
    leave = std::min(leave, s1);
  }
  return enter <= leave ? RayEntry{true, enter} : RayEntry{};
}

}  // namespace dynav
