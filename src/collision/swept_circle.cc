#include "collision/swept_circle.h"

#include <algorithm>
#include <cmath>

namespace dynav {

SweptContact SweepCircles(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1,
                          double contact_distance) {
  // Relative position d(t) = d0 + t e; |d(t)|^2 is a quadratic in t.
  const Vec2 d0 = a0 - b0;
  const Vec2 e = (a1 - b1) - d0;
  const double ee = e.squaredNorm();
  const double de = d0.dot(e);
  const double dd = d0.squaredNorm();

  SweptContact result;
  const double t_closest = ee > 0.0 ? std::clamp(-de / ee, 0.0, 1.0) : 0.0;
  result.min_distance = (d0 + t_closest * e).norm();

  const double r2 = contact_distance * contact_distance;
  if (dd < r2) {
    result.hit = true;
    result.time = 0.0;
    return result;
  }
  if (result.min_distance >= contact_distance) return result;
  // Entering: the smaller root of ee t^2 + 2 de t + (dd - r2) = 0, written in
  // the cancellation-free form (dd - r2) / (-de + sqrt(disc)).
  const double disc = std::max(0.0, de * de - ee * (dd - r2));
  result.hit = true;
  result.time = std::clamp((dd - r2) / (-de + std::sqrt(disc)), 0.0, 1.0);
  return result;
}

}  // namespace dynav
