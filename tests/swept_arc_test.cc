#include "collision/swept_arc.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

namespace dynav {
namespace {


// How many random cases the dense-sampling tests run: a sample here, a
// million from scripts/check_swept_arc.sh (docs/MODEL.md gives its result).
int RandomCases(int fallback) {
  const char* n = std::getenv("DYNAV_ARC_CASES");
  return n != nullptr ? std::atoi(n) : fallback;
}

TEST(SweptArcTest, ClosedFormMatchesIntegratedMotion) {
  // Euler steps of the unicycle's ODE converge to Arc::At.
  const Arc arc{Vec2(1, 2), 0.3, 1.7, -2.1};
  const int steps = 200000;
  Vec2 p = arc.start;
  double heading = arc.heading;
  for (int i = 0; i < steps; ++i) {
    const double mid = heading + 0.5 * arc.omega / steps;  // midpoint rule
    p += arc.speed / steps * Vec2(std::cos(mid), std::sin(mid));
    heading += arc.omega / steps;
  }
  EXPECT_NEAR((p - arc.At(1.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(arc.HeadingAt(1.0), 0.3 - 2.1, 1e-15);
  // A piece is the same motion.
  const Arc piece = arc.Piece(0.25, 0.75);
  EXPECT_NEAR((piece.At(0.5) - arc.At(0.5)).norm(), 0.0, 1e-14);
  EXPECT_NEAR((piece.At(1.0) - arc.At(0.75)).norm(), 0.0, 1e-14);
  // A quarter circle of radius 1 about (0, 1).
  const Arc quarter{Vec2(0, 0), 0.0, M_PI / 2, M_PI / 2};
  EXPECT_NEAR((quarter.At(1.0) - Vec2(1, 1)).norm(), 0.0, 1e-15);
}

// The half circle of radius 1 about (0, 1), from (0, 0) through (1, 1) at
// t = 1/2 to (0, 2): the hand-worked cases below ride on it.
const Arc kHalfCircle{Vec2(0, 0), 0.0, M_PI, M_PI};

TEST(SweptArcTest, GrazingAStaticDiskByHand) {
  // To (3, 1) the squared distance is 10 - 6 sin(pi t): least, 2, at t = 1/2.
  const SweptContact clear = SweepArcCircle(kHalfCircle, Vec2(3, 1), Vec2(3, 1), 2.0 - 1e-6);
  EXPECT_FALSE(clear.hit);
  EXPECT_NEAR(clear.min_distance, 2.0, 1e-9);
  const double r = 2.001;
  const SweptContact touch = SweepArcCircle(kHalfCircle, Vec2(3, 1), Vec2(3, 1), r);
  ASSERT_TRUE(touch.hit);
  EXPECT_NEAR(touch.time, std::asin((10 - r * r) / 6) / M_PI, 1e-9);
}

TEST(SweptArcTest, TangentToAMovingDiskByHand) {
  // The obstacle rides the arc's centre line x = 3 up from (3, 0) to
  // (3, 2): at t its centre is (3, 2t), at t = 1/2 it is (3, 1), distance 2,
  // the least (d^2 = (3 - sin)^2 + (1 - cos - 2t)^2 grows both ways).
  const SweptContact clear = SweepArcCircle(kHalfCircle, Vec2(3, 0), Vec2(3, 2), 2.0 - 1e-6);
  EXPECT_FALSE(clear.hit);
  const SweptContact touch = SweepArcCircle(kHalfCircle, Vec2(3, 0), Vec2(3, 2), 2.0 + 1e-6);
  EXPECT_TRUE(touch.hit);
  EXPECT_NEAR(touch.time, 0.5, 1e-3);
}

TEST(SweptArcTest, ContactInsideTheArcThatEndPointsAndChordMiss) {
  // The obstacle at (1.2, 1), contact 0.5: the arc passes 0.2 from it at
  // t = 1/2, its ends are 1.56 away and its chord x = 0 is 1.2 away.
  const SweptContact c = SweepArcCircle(kHalfCircle, Vec2(1.2, 1), Vec2(1.2, 1), 0.5);
  ASSERT_TRUE(c.hit);
  // sin-phi form: (1.2 - sin)^2 + cos^2 = 0.25 -> sin = (1.44 + 1 - 0.25) / 2.4.
  EXPECT_NEAR(c.time, std::asin((1.44 + 1 - 0.25) / 2.4) / M_PI, 1e-9);
  EXPECT_NEAR(c.min_distance, 0.2, 1e-9);
  const SweptContact chord = SweepCircles(kHalfCircle.At(0), kHalfCircle.At(1), Vec2(1.2, 1), Vec2(1.2, 1), 0.5);
  EXPECT_FALSE(chord.hit);
  EXPECT_GT((kHalfCircle.At(0) - Vec2(1.2, 1)).norm(), 0.5);
  EXPECT_GT((kHalfCircle.At(1) - Vec2(1.2, 1)).norm(), 0.5);
}

TEST(SweptArcTest, StaticCellAndBorderByHand) {
  // The half circle about (2, 2.5) from (2, 1.5): widest at (3, 2.5) at
  // t = 1/2. The blocked cell [4, 5) x [2, 3) faces it with the middle of
  // its side x = 4 (its corners stay 1.06 or more away).
  const Arc arc{Vec2(2, 1.5), 0.0, M_PI, M_PI};
  const auto none = [](int, int) { return false; };
  const auto cell = [](int x, int y) { return x == 4 && y == 2; };
  EXPECT_FALSE(SweepArcStatic(arc, 0.5, 10, 10, none).hit);
  EXPECT_FALSE(SweepArcStatic(arc, 0.5, 10, 10, cell).hit);
  // Radius 1 reaches exactly x = 4: touching, not overlapping.
  EXPECT_FALSE(SweepArcStatic(arc, 1.0, 10, 10, cell).hit);
  const SweptHit in = SweepArcStatic(arc, 1.01, 10, 10, cell);
  ASSERT_TRUE(in.hit);
  // x(t) = 2 + sin(pi t) reaches 4 - 1.01 = 2.99 where sin(pi t) = 0.99.
  EXPECT_NEAR(in.time, std::asin(0.99) / M_PI, 1e-9);
  // The border of an arena 4 wide, the same way.
  EXPECT_FALSE(SweepArcStatic(arc, 1.0, 4, 10, none).hit);
  const SweptHit border = SweepArcStatic(arc, 1.01, 4, 10, none);
  ASSERT_TRUE(border.hit);
  EXPECT_NEAR(border.time, std::asin(0.99) / M_PI, 1e-9);
  // End points alone see nothing: both ends are clear of the cell.
  EXPECT_FALSE(SweepDiskStatic(arc.At(0), arc.At(0), 1.01, 10, 10, cell).hit);
  EXPECT_FALSE(SweepDiskStatic(arc.At(1), arc.At(1), 1.01, 10, 10, cell).hit);
}

// The first sampled overlap and the smallest sampled distance of the arc
// against the moving disk, at n + 1 instants.
struct Sampled {
  double first = 2.0;
  double min_distance = INFINITY;
};
Sampled SampleCircle(const Arc& arc, const Vec2& b0, const Vec2& b1, double r, int n) {
  Sampled s;
  for (int i = 0; i <= n; ++i) {
    const double t = double(i) / n;
    const double d = (arc.At(t) - (b0 + (b1 - b0) * t)).norm();
    s.min_distance = std::min(s.min_distance, d);
    if (d < r && s.first > 1.0) s.first = t;
  }
  return s;
}

TEST(SweptArcTest, MovingDisksAgreeWithDenseSampling) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int cases = RandomCases(20000);
  const int n = 400;
  int hits = 0;
  for (int k = 0; k < cases; ++k) {
    const Arc arc{Vec2(2 * u(rng), 2 * u(rng)), M_PI * u(rng), 1.5 + 1.5 * u(rng), M_PI * u(rng)};
    const Vec2 b0(3 * u(rng), 3 * u(rng));
    const Vec2 b1 = b0 + Vec2(2 * u(rng), 2 * u(rng));
    const double r = 1.75 + 1.25 * u(rng);
    const SweptContact c = SweepArcCircle(arc, b0, b1, r);
    const Sampled s = SampleCircle(arc, b0, b1, r, n);
    const double lipschitz = std::abs(arc.speed) + (b1 - b0).norm();
    SCOPED_TRACE(k);
    // Never a miss: a sampled overlap is found, at or before it.
    if (s.first <= 1.0) {
      ASSERT_TRUE(c.hit);
      ASSERT_LE(c.time, s.first + 1e-12);
    }
    if (c.hit) {
      ++hits;
      // A real contact (to the tolerance), and no sampled overlap before it
      // that the sweep skipped: the disks' distance between samples moves at
      // most lipschitz / n.
      ASSERT_LT((arc.At(c.time) - (b0 + (b1 - b0) * c.time)).norm(), r + 1e-8);
      if (s.first <= 1.0) ASSERT_GE(c.time, s.first - 1.0 / n);
    }
    ASSERT_LE(c.min_distance, s.min_distance + 1e-9);
    ASSERT_GE(c.min_distance, s.min_distance - lipschitz / n);
  }
  EXPECT_GT(hits, cases / 10);
  EXPECT_LT(hits, cases - cases / 10);
}

// ArcProvablyClear is the lattice's shortcut: it may only say clear where
// SweepArcCircle finds no contact, and on cases near a contact (as the
// planner's are) it should often decide.
TEST(SweptArcTest, ProvablyClearOnlyWhereTheSweepFindsNoContact) {
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int cases = RandomCases(20000);
  int clear = 0, proven = 0;
  for (int k = 0; k < cases; ++k) {
    const Arc arc{Vec2(2 * u(rng), 2 * u(rng)), M_PI * u(rng), 0.5 + 0.5 * u(rng), 0.8 * u(rng)};
    const Vec2 b0(4 * u(rng), 4 * u(rng));
    const Vec2 b1 = b0 + Vec2(0.5 * u(rng), 0.5 * u(rng));
    // Contact distances around the closest approach, some within 1e-8 of it.
    const double least = SweepArcCircle(arc, b0, b1, 0.0).min_distance;
    const double r = std::max(0.0, least + (k % 4 == 0 ? 1e-8 : 0.5) * u(rng));
    const SweptContact c = SweepArcCircle(arc, b0, b1, r);
    const bool shortcut = ArcProvablyClear(arc, b0, b1, r);
    SCOPED_TRACE(k);
    if (shortcut) ASSERT_FALSE(c.hit);
    clear += !c.hit;
    proven += shortcut;
  }
  EXPECT_GT(clear, cases / 4);
  EXPECT_GT(proven, clear / 2);
  std::printf("%d of %d cases clear, %d proven so\n", clear, cases, proven);
}

// Whether the disk at p of radius r overlaps the border of the arena
// [0, w] x [0, h] or a blocked cell.
template <typename IsStatic>
bool OverlapsStatic(const Vec2& p, double r, int w, int h, const IsStatic& is_static) {
  if (p.x() < r || p.y() < r || p.x() > w - r || p.y() > h - r) return true;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!is_static(x, y)) continue;
      const Vec2 nearest(std::clamp(p.x(), double(x), x + 1.0), std::clamp(p.y(), double(y), y + 1.0));
      if ((p - nearest).norm() < r) return true;
    }
  return false;
}

TEST(SweptArcTest, StaticCellsAgreeWithDenseSampling) {
  std::mt19937_64 rng(2323);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int cases = RandomCases(20000) / 10;
  const int n = 400;
  const int w = 8, h = 8;
  int hits = 0;
  for (int k = 0; k < cases; ++k) {
    std::vector<char> blocked(w * h);
    for (char& b : blocked) b = u(rng) < 0.12;
    const auto is_static = [&](int x, int y) { return blocked[y * w + x] != 0; };
    const Arc arc{Vec2(1 + 6 * u(rng), 1 + 6 * u(rng)), 2 * M_PI * u(rng), 3 * u(rng), M_PI * (2 * u(rng) - 1)};
    const double r = 0.2 + 0.4 * u(rng);
    const SweptHit c = SweepArcStatic(arc, r, w, h, is_static);
    double first = 2.0;
    for (int i = 0; i <= n && first > 1.0; ++i)
      if (OverlapsStatic(arc.At(double(i) / n), r, w, h, is_static)) first = double(i) / n;
    SCOPED_TRACE(k);
    if (first <= 1.0) {
      ASSERT_TRUE(c.hit);
      ASSERT_LE(c.time, first + 1e-12);
    }
    if (c.hit) {
      ++hits;
      ASSERT_TRUE(OverlapsStatic(arc.At(std::min(1.0, c.time + 1e-7)), r, w, h, is_static) ||
                  OverlapsStatic(arc.At(c.time), r + 1e-8, w, h, is_static));
      if (first <= 1.0) ASSERT_GE(c.time, first - 1.0 / n);
    }
  }
  EXPECT_GT(hits, cases / 10);
}

}  // namespace
}  // namespace dynav
