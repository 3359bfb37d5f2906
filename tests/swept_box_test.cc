#include "collision/swept_box.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace dynav {
namespace {

// Distance from p to the box [lo, hi], written out here, not taken from the
// code under test.
double BoxDistance(const Vec2& p, const Vec2& lo, const Vec2& hi) {
  const double dx = std::max({lo.x() - p.x(), 0.0, p.x() - hi.x()});
  const double dy = std::max({lo.y() - p.y(), 0.0, p.y() - hi.y()});
  return std::hypot(dx, dy);
}

const Vec2 kLo(2, 3), kHi(3, 4);  // the cell (2, 3)

TEST(SweptBoxTest, HeadOnAgainstAFaceIsClosedForm) {
  // Centre from x = 0 to x = 2 at y = 3.5, radius 0.5: contact when x = 1.5.
  const SweptHit h = SweepDiskBox(Vec2(0, 3.5), Vec2(2, 3.5), 0.5, kLo, kHi);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.time, 0.75, 1e-15);
  EXPECT_FALSE(SweepDiskBox(Vec2(0, 3.5), Vec2(1.5, 3.5), 0.5, kLo, kHi).hit);  // ends touching
}

TEST(SweptBoxTest, CornerContactIsTheCircleAroundTheCorner) {
  // Along y = 3 - 0.3 towards the corner (2, 3): the rounded corner of radius
  // 0.5 is met where (x - 2)^2 + 0.3^2 = 0.25, x = 2 - 0.4.
  const SweptHit h = SweepDiskBox(Vec2(0, 2.7), Vec2(2, 2.7), 0.5, kLo, kHi);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.time, 1.6 / 2.0, 1e-12);
  // From (1.5, 2.5) to (3.5, 3.5) the disk meets the rounded corner at lo
  // first: |(2t - 0.5, t - 0.5)| = 0.5 gives 5t^2 - 3t + 0.25 = 0, t = 0.1
  // (the widened boxes are entered at t = 0.25 and 0.5).
  const SweptHit corner = SweepDiskBox(Vec2(1.5, 2.5), Vec2(3.5, 3.5), 0.5, kLo, kHi);
  ASSERT_TRUE(corner.hit);
  EXPECT_NEAR(corner.time, 0.1, 1e-12);
  // The case: a knight's move (2, 1) from cell (0, 0), which touches
  // the blocked cell (0, 1) above it, keeps its centre line out of that cell
  // but its disk moves into it at once (0.276 deep at the corner (1, 1)).
  const SweptHit knight = SweepDiskBox(Vec2(0.5, 0.5), Vec2(2.5, 1.5), 0.5, Vec2(0, 1), Vec2(1, 2));
  ASSERT_TRUE(knight.hit);
  EXPECT_EQ(knight.time, 0.0);
  EXPECT_FALSE(SweepDiskBox(Vec2(0.5, 0.5), Vec2(2.5, 1.5), 0.5 - 0.277, Vec2(0, 1), Vec2(1, 2)).hit);
  EXPECT_TRUE(SweepDiskBox(Vec2(0.5, 0.5), Vec2(2.5, 1.5), 0.5 - 0.275, Vec2(0, 1), Vec2(1, 2)).hit);
}

TEST(SweptBoxTest, TangentMotionsDoNotTouch) {
  // Sliding along a face at exactly r, and along the diagonal past a corner
  // at exactly r, both only touch.
  EXPECT_FALSE(SweepDiskBox(Vec2(1.5, 0), Vec2(1.5, 9), 0.5, kLo, kHi).hit);
  EXPECT_FALSE(SweepDiskBox(Vec2(0, 4.5), Vec2(9, 4.5), 0.5, kLo, kHi).hit);
  // Past the corner (3, 4) on the line tangent to its rounded corner of
  // radius 0.625 at (3.5, 4.375); every coordinate is a dyadic fraction, so
  // the closest distance is exactly the radius.
  EXPECT_FALSE(SweepDiskBox(Vec2(5, 2.375), Vec2(2, 6.375), 0.625, kLo, kHi).hit);
  EXPECT_TRUE(SweepDiskBox(Vec2(5, 2.375), Vec2(2, 6.375), 0.625 + 1e-9, kLo, kHi).hit);
  // Diagonal along a corner: from (1.5, 4.5) to (3.5, 6.5) the disk keeps 0.5
  // from the top face's corner (2, 4) only at the start.
  EXPECT_FALSE(SweepDiskBox(Vec2(1.5, 4.5), Vec2(3.5, 6.5), 0.5, kLo, kHi).hit);
}

TEST(SweptBoxTest, OverlapAtStartHitsAtZeroAndAStandingDiskIsTested) {
  EXPECT_EQ(SweepDiskBox(Vec2(1.6, 3.5), Vec2(0, 3.5), 0.5, kLo, kHi).time, 0.0);
  EXPECT_TRUE(SweepDiskBox(Vec2(1.6, 3.5), Vec2(1.6, 3.5), 0.5, kLo, kHi).hit);
  EXPECT_FALSE(SweepDiskBox(Vec2(1.5, 3.5), Vec2(1.5, 3.5), 0.5, kLo, kHi).hit);
}

TEST(SweptBoxTest, BorderIsLeavingTheArena) {
  // 10 x 8 arena, radius 0.5: on the border cells the disk only touches.
  EXPECT_FALSE(SweepDiskBorder(Vec2(0.5, 0.5), Vec2(9.5, 7.5), 0.5, 10, 8).hit);
  EXPECT_FALSE(SweepDiskBorder(Vec2(0.5, 0.5), Vec2(0.5, 7.5), 0.5, 10, 8).hit);
  const SweptHit h = SweepDiskBorder(Vec2(0.5, 0.5), Vec2(0.5, 7.5), 0.8, 10, 8);
  ASSERT_TRUE(h.hit);
  EXPECT_EQ(h.time, 0.0);
  const SweptHit top = SweepDiskBorder(Vec2(5, 5), Vec2(5, 9), 0.5, 10, 8);
  ASSERT_TRUE(top.hit);
  EXPECT_NEAR(top.time, 2.5 / 4.0, 1e-15);
}

TEST(SweptBoxTest, StaticGridTakesTheEarliestCell) {
  // Cells (3, 0) and (5, 0) blocked in a 8 x 1 strip; a disk of radius 0.4
  // running right along y = 0.5 meets (3, 0) first, at x = 2.6.
  const auto blocked = [](int x, int y) { return y == 0 && (x == 3 || x == 5); };
  const SweptHit h = SweepDiskStatic(Vec2(0.5, 0.5), Vec2(7.5, 0.5), 0.4, 8, 1, blocked);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.time, 2.1 / 7.0, 1e-12);
  EXPECT_FALSE(SweepDiskStatic(Vec2(0.5, 0.5), Vec2(2.5, 0.5), 0.5, 8, 1, blocked).hit);
}

TEST(SweptBoxTest, AgreesWithDenseSamplingOnRandomMoves) {
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> u(0.0, 6.0), radius(0.0, 1.2);
  int hits = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Vec2 a(u(rng), u(rng)), b(u(rng), u(rng));
    // A third of the moves start or end on half-integers (cell centres), so
    // grid-aligned and tangent cases are sampled too.
    const Vec2 a2 = trial % 3 == 0 ? Vec2(std::floor(a.x()) + 0.5, std::floor(a.y()) + 0.5) : a;
    const Vec2 b2 = trial % 3 == 0 ? Vec2(std::floor(b.x()) + 0.5, std::floor(b.y()) + 0.5) : b;
    const double r = trial % 3 == 0 ? 0.5 : radius(rng);
    const SweptHit h = SweepDiskBox(a2, b2, r, kLo, kHi);
    double sampled_min = 1e9, sampled_first = 2.0;
    constexpr int kSamples = 20000;
    for (int k = 0; k <= kSamples; ++k) {
      const double t = double(k) / kSamples;
      const double dist = BoxDistance(a2 + t * (b2 - a2), kLo, kHi);
      sampled_min = std::min(sampled_min, dist);
      if (dist < r && sampled_first > 1.0) sampled_first = t;
    }
    const double step = (b2 - a2).norm() / kSamples;
    if (sampled_min < r - 1e-9) {
      ASSERT_TRUE(h.hit) << trial;
      EXPECT_LE(h.time, sampled_first + 1e-12) << trial;
      EXPECT_GE(h.time, sampled_first - 1.0 / kSamples - 1e-12) << trial;
      ++hits;
    }
    // Sampling may miss a brush shorter than one sample; never more than
    // one step deep.
    if (h.hit) {
      EXPECT_LT(sampled_min, r + step + 1e-12) << trial;
    } else {
      EXPECT_GE(sampled_min, r - 1e-12) << trial;
    }
  }
  EXPECT_GT(hits, 300);  // the random moves do reach the box
}

}  // namespace
}  // namespace dynav
