// Helbing and Molnar's social force (1995); see social_force.h.
#include "plan/social_force.h"

#include <cmath>

namespace dynav {

Vec2 SocialDrivingForce(const Vec2& velocity, const Vec2& e, const SocialForceParams& p) {
  return (p.v0 * e - velocity) / p.tau;
}

Vec2 SocialAgentRepulsion(const SocialAgent& a, const SocialAgent& b, const SocialForceParams& p) {
  const Vec2 r = a.position - b.position;
  const Vec2 step = b.velocity * p.delta_t;  // v_b delta_t e_b
  const Vec2 y = r - step;
  const double rl = r.norm(), yl = y.norm(), sum = rl + yl;
  const double b2 = sum * sum - step.squaredNorm();  // (2b)^2
  if (rl == 0.0 || yl == 0.0 || b2 <= 0.0) return Vec2::Zero();  // a on b's step: no direction
  const double b_axis = 0.5 * std::sqrt(b2);
  // -grad_r V(b) = (V / sigma) grad_r b, grad_r b = (|r| + |y|) (r/|r| + y/|y|) / (4 b).
  const double potential = p.V0 * std::exp(-(b_axis - (a.radius + b.radius)) / p.sigma);
  return (potential / p.sigma) * sum / (4.0 * b_axis) * (r / rl + y / yl);
}

double SocialSightWeight(const Vec2& e, const Vec2& f, const SocialForceParams& p) {
  constexpr double kPi = 3.14159265358979323846;
  return e.dot(f) >= f.norm() * std::cos(p.phi * kPi / 180.0) ? 1.0 : p.c;
}

Vec2 SocialWallRepulsion(const SocialAgent& a, const LineSegment& wall, const SocialForceParams& p) {
  const Vec2 r = a.position - NearestOnSegment(wall, a.position);  // r_aB
  const double d = r.norm();
  if (d == 0.0) return Vec2::Zero();
  return (p.U0 / p.R) * std::exp(-(d - a.radius) / p.R) * (r / d);
}

Vec2 SocialForce(const SocialAgent& a, const Vec2& e, const std::vector<SocialAgent>& others,
                 const std::vector<LineSegment>& walls, const SocialForceParams& p) {
  Vec2 force = SocialDrivingForce(a.velocity, e, p);
  for (const SocialAgent& b : others) {
    const Vec2 f = SocialAgentRepulsion(a, b, p);
    force += SocialSightWeight(e, -f, p) * f;
  }
  for (const LineSegment& wall : walls) force += SocialWallRepulsion(a, wall, p);
  return force;
}

}  // namespace dynav
