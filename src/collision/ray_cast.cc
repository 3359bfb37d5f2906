#include "collision/ray_cast.h"

#include <algorithm>
#include <cmath>
#include <limits>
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

RayEntry RayCellsEntry(const Vec2& origin, const Vec2& direction, double max_distance, const ArenaDef& arena) {
  if (arena.blocked.empty()) return RayEntry{};
  const double inf = std::numeric_limits<double>::infinity();
  const double dx = direction.x(), dy = direction.y();
  int x = std::clamp(static_cast<int>(std::floor(origin.x())), 0, arena.width - 1);
  int y = std::clamp(static_cast<int>(std::floor(origin.y())), 0, arena.height - 1);
  if (arena.IsBlocked(Cell{x, y})) return RayEntry{true, 0.0};
  const int sx = dx > 0.0 ? 1 : -1, sy = dy > 0.0 ? 1 : -1;
  // The s at which the ray crosses the next vertical (horizontal) grid
  // line, divided as RayBoxEntry divides a slab's near side, so that a
  // corner is a tie exactly when RayBoxEntry finds one.
  const auto next_x = [&](int cx) { return dx == 0.0 ? inf : ((dx > 0.0 ? cx + 1 : cx) - origin.x()) / dx; };
  const auto next_y = [&](int cy) { return dy == 0.0 ? inf : ((dy > 0.0 ? cy + 1 : cy) - origin.y()) / dy; };
  const auto blocked = [&](int cx, int cy) {
    return cx >= 0 && cy >= 0 && cx < arena.width && cy < arena.height && arena.IsBlocked(Cell{cx, cy});
  };
  double tx = next_x(x), ty = next_y(y);
  for (;;) {
    const double s = std::min(tx, ty);
    if (!(s <= max_distance)) return RayEntry{};
    if (tx == ty) {
      // Through a corner: the closed cells on both sides are touched too.
      if (blocked(x + sx, y) || blocked(x, y + sy) || blocked(x + sx, y + sy)) return RayEntry{true, s};
      x += sx;
      y += sy;
      tx = next_x(x);
      ty = next_y(y);
    } else if (tx < ty) {
      x += sx;
      if (blocked(x, y)) return RayEntry{true, s};
      tx = next_x(x);
    } else {
      y += sy;
      if (blocked(x, y)) return RayEntry{true, s};
      ty = next_y(y);
    }
    if (x < 0 || y < 0 || x >= arena.width || y >= arena.height) return RayEntry{};
  }
}

double RayBorderExit(const Vec2& origin, const Vec2& direction, double width, double height) {
  double exit = std::numeric_limits<double>::infinity();
  const double hi[2] = {width, height};
  for (int axis = 0; axis < 2; ++axis) {
    const double d = direction[axis];
    if (d > 0.0) exit = std::min(exit, (hi[axis] - origin[axis]) / d);
    if (d < 0.0) exit = std::min(exit, (0.0 - origin[axis]) / d);
  }
  return std::max(exit, 0.0);
}

}  // namespace dynav
