#include "collision/swept_box.h"

#include <limits>

#include "collision/swept_circle.h"

namespace dynav {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The earliest t in [0, 1] at which a + t (b - a) lies inside the open box
// (lo, hi); each bound may be infinite. Per axis the open slab holds an open
// interval of t; the point is inside on their intersection.
SweptHit EnterOpenBox(const Vec2& a, const Vec2& b, const Vec2& lo, const Vec2& hi) {
  double enter = -kInf, leave = kInf;
  for (int axis = 0; axis < 2; ++axis) {
    const double p = a[axis], d = b[axis] - a[axis];
    if (d == 0.0) {
      if (!(lo[axis] < p && p < hi[axis])) return SweptHit{};
      continue;
    }
    double t0 = (lo[axis] - p) / d, t1 = (hi[axis] - p) / d;
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    leave = std::min(leave, t1);
  }
  // The open interval (enter, leave) must meet [0, 1].
  if (!(enter < leave && enter < 1.0 && leave > 0.0)) return SweptHit{};
  return SweptHit{true, std::max(enter, 0.0)};
}

void KeepFirst(const SweptHit& h, SweptHit* first) {
  if (h.hit && (!first->hit || h.time < first->time)) *first = h;
}

}  // namespace

SweptHit SweepDiskBox(const Vec2& a, const Vec2& b, double r, const Vec2& lo, const Vec2& hi) {
  // The rounded rectangle is the union of two open boxes (the box widened by
  // r along x, and along y) and four open disks of radius r at its corners;
  // the first entry into the union is the first entry into any of them.
  SweptHit first = EnterOpenBox(a, b, Vec2(lo.x() - r, lo.y()), Vec2(hi.x() + r, hi.y()));
  KeepFirst(EnterOpenBox(a, b, Vec2(lo.x(), lo.y() - r), Vec2(hi.x(), hi.y() + r)), &first);
  if (r > 0.0) {
    for (const Vec2& corner : {lo, hi, Vec2(lo.x(), hi.y()), Vec2(hi.x(), lo.y())}) {
      const SweptContact c = SweepCircles(a, b, corner, corner, r);
      KeepFirst(SweptHit{c.hit, c.time}, &first);
    }
  }
  return first;
}

SweptHit SweepDiskBorder(const Vec2& a, const Vec2& b, double r, int width, int height) {
  // Outside the arena, shrunk by r: four open half-planes.
  SweptHit first = EnterOpenBox(a, b, Vec2(-kInf, -kInf), Vec2(r, kInf));
  KeepFirst(EnterOpenBox(a, b, Vec2(width - r, -kInf), Vec2(kInf, kInf)), &first);
  KeepFirst(EnterOpenBox(a, b, Vec2(-kInf, -kInf), Vec2(kInf, r)), &first);
  KeepFirst(EnterOpenBox(a, b, Vec2(-kInf, height - r), Vec2(kInf, kInf)), &first);
  return first;
}

}  // namespace dynav
