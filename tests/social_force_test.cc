// The social force model (src/plan/social_force.h) against closed forms of
// Helbing and Molnar's terms, and its agent repulsion against a numerical
// gradient of the elliptical potential, with the ellipse built here from its
// foci.
#include "plan/social_force.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace dynav {
namespace {

// One agent, one standing neighbour 2 ahead (radii 0.5 each), the paper's
// V0 = 2.1 and sigma = 0.3: b is the centre distance, so the push is
// (V0 / sigma) exp(-(2 - 1) / sigma) straight back; in front of an agent
// walking towards it, so of full weight; the driving term (v0 e - v) / tau.
TEST(SocialForceTest, OneAgentAndOneNeighbourInClosedForm) {
  SocialForceParams p;  // v0 1, tau 1, V0 2.1, sigma 0.3, phi 100, c 0.5
  const SocialAgent a{Vec2(0, 0), Vec2(0.5, 0), 0.5}, b{Vec2(2, 0), Vec2(0, 0), 0.5};
  const double push = 2.1 / 0.3 * std::exp(-1.0 / 0.3);  // 0.2496...
  const Vec2 f = SocialAgentRepulsion(a, b, p);
  EXPECT_NEAR(f.x(), -push, 1e-12);
  EXPECT_NEAR(f.y(), 0.0, 1e-12);
  const Vec2 e(1, 0);
  EXPECT_EQ(SocialSightWeight(e, -f, p), 1.0);
  EXPECT_EQ(SocialSightWeight(-e, -f, p), 0.5);  // behind an agent walking away
  const Vec2 total = SocialForce(a, e, {b}, {}, p);
  EXPECT_NEAR(total.x(), (1.0 * 1 - 0.5) / 1.0 - push, 1e-12);
  EXPECT_NEAR(total.y(), 0.0, 1e-12);
  // Walking away: the same push at weight c.
  const Vec2 away = SocialForce(a, -e, {b}, {}, p);
  EXPECT_NEAR(away.x(), (-1.0 - 0.5) - 0.5 * push, 1e-12);
}

// A wall 1.5 below a disk of radius 0.5: U0 / R exp(-(1.5 - 0.5) / R) up.
TEST(SocialForceTest, AWallPushesByItsExponentialPotential) {
  SocialForceParams p;  // U0 10, R 0.2
  const SocialAgent a{Vec2(3, 1.5), Vec2::Zero(), 0.5};
  const Vec2 f = SocialWallRepulsion(a, LineSegment{Vec2(0, 0), Vec2(10, 0)}, p);
  EXPECT_NEAR(f.x(), 0.0, 1e-15);
  EXPECT_NEAR(f.y(), 10.0 / 0.2 * std::exp(-1.0 / 0.2), 1e-12);
  // Past the segment's end the nearest point is the end.
  const SocialAgent beyond{Vec2(11, 1), Vec2::Zero(), 0.0};
  const Vec2 g = SocialWallRepulsion(beyond, LineSegment{Vec2(0, 0), Vec2(10, 0)}, p);
  const double d = std::sqrt(2.0);
  EXPECT_NEAR(g.x(), 50.0 * std::exp(-d / 0.2) / d, 1e-12);
  EXPECT_NEAR(g.y(), 50.0 * std::exp(-d / 0.2) / d, 1e-12);
}

// V(b) with b the semi-minor axis of the ellipse through a whose foci are
// b's position and b's position delta_t ahead: sqrt(major^2 - focal^2) / 2,
// major = the sum of a's distances to the foci.
double EllipticalPotential(const Vec2& a, const SocialAgent& b, double radius_a, const SocialForceParams& p) {
  const Vec2 f1 = b.position, f2 = b.position + b.velocity * p.delta_t;
  const double major = (a - f1).norm() + (a - f2).norm(), focal = (f2 - f1).norm();
  const double semi_minor = 0.5 * std::sqrt(major * major - focal * focal);
  return p.V0 * std::exp(-(semi_minor - (radius_a + b.radius)) / p.sigma);
}

TEST(SocialForceTest, AgentRepulsionIsMinusTheGradientOfTheEllipticalPotential) {
  SocialForceParams p;
  std::mt19937 random(1995);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  for (int trial = 0; trial < 500; ++trial) {
    const SocialAgent b{Vec2(u(random), u(random)), Vec2(0.5 * u(random), 0.5 * u(random)), 0.3};
    const SocialAgent a{Vec2(u(random), u(random)), Vec2::Zero(), 0.2};
    const double h = 1e-6;
    const Vec2 numeric(-(EllipticalPotential(a.position + Vec2(h, 0), b, a.radius, p) -
                         EllipticalPotential(a.position - Vec2(h, 0), b, a.radius, p)) / (2 * h),
                       -(EllipticalPotential(a.position + Vec2(0, h), b, a.radius, p) -
                         EllipticalPotential(a.position - Vec2(0, h), b, a.radius, p)) / (2 * h));
    const Vec2 f = SocialAgentRepulsion(a, b, p);
    EXPECT_NEAR((f - numeric).norm(), 0.0, 1e-5 * std::max(1.0, numeric.norm())) << trial;
  }
}

}  // namespace
}  // namespace dynav
