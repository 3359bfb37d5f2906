#include "collision/swept_circle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace dynav {
namespace {

TEST(SweptCircleTest, HeadOnFirstContactIsClosedForm) {
  // Gap 10 closing at 4 per unit time, contact distance 2: touch at t = 2.
  const SweptContact c =
      SweepCircles(Vec2(0, 0), Vec2(2, 0), Vec2(10, 0), Vec2(8, 0), 2.0);
  // Over t in [0,1] the gap shrinks from 10 to 6: no contact yet.
  EXPECT_FALSE(c.hit);
  EXPECT_NEAR(c.min_distance, 6.0, 1e-12);
  const SweptContact d = SweepCircles(Vec2(0, 0), Vec2(4, 0), Vec2(10, 0), Vec2(2, 0), 2.0);
  EXPECT_TRUE(d.hit);
  EXPECT_NEAR(d.time, 2.0 / 3.0, 1e-12);  // gap 10 - 12t = 2
}

TEST(SweptCircleTest, PassingAtClearanceDoesNotTouch) {
  const SweptContact c = SweepCircles(Vec2(0, 0), Vec2(0, 0), Vec2(-5, 2.01), Vec2(5, 2.01), 2.0);
  EXPECT_FALSE(c.hit);
  EXPECT_NEAR(c.min_distance, 2.01, 1e-12);
}

TEST(SweptCircleTest, TunnellingBetweenSamplesIsCaught) {
  // Both endpoints far apart, but the disks cross through each other mid-step.
  const SweptContact c = SweepCircles(Vec2(0, 0), Vec2(0, 0), Vec2(-3, 0), Vec2(3, 0), 1.0);
  EXPECT_TRUE(c.hit);
  EXPECT_NEAR(c.time, 2.0 / 6.0, 1e-12);
  EXPECT_NEAR(c.min_distance, 0.0, 1e-12);
}

TEST(SweptCircleTest, OverlapAtStartHitsAtZero) {
  const SweptContact c = SweepCircles(Vec2(0, 0), Vec2(1, 0), Vec2(0.5, 0), Vec2(5, 0), 1.0);
  EXPECT_TRUE(c.hit);
  EXPECT_EQ(c.time, 0.0);
}

TEST(SweptCircleTest, AgreesWithDenseSamplingOnRandomMotions) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec2 a0(u(rng), u(rng)), a1(u(rng), u(rng)), b0(u(rng), u(rng)), b1(u(rng), u(rng));
    const double r = 1.0;
    const SweptContact c = SweepCircles(a0, a1, b0, b1, r);
    double sampled_min = 1e9, sampled_first = 2.0;
    constexpr int kSamples = 20000;
    for (int k = 0; k <= kSamples; ++k) {
      const double t = double(k) / kSamples;
      const double dist = ((a0 + t * (a1 - a0)) - (b0 + t * (b1 - b0))).norm();
      sampled_min = std::min(sampled_min, dist);
      if (dist < r && sampled_first > 1.0) sampled_first = t;
    }
    // The exact minimum is never above a sampled one, and sampling misses it
    // by at most the relative motion of one sample interval.
    const double step = ((a1 - a0) - (b1 - b0)).norm() / kSamples;
    EXPECT_LE(c.min_distance, sampled_min + 1e-12);
    EXPECT_GE(c.min_distance, sampled_min - step);
    if (sampled_min < r - 1e-6) {
      ASSERT_TRUE(c.hit);
      EXPECT_NEAR(c.time, sampled_first, 2.0 / kSamples);
    }
    if (sampled_min > r + 1e-6) EXPECT_FALSE(c.hit);
  }
}

}  // namespace
}  // namespace dynav
