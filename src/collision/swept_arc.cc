#include "collision/swept_arc.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <vector>

namespace dynav {
namespace {

constexpr double kArcPi = 3.141592653589793;
constexpr double kArcInf = std::numeric_limits<double>::infinity();

// sin(x) / x, 1 at 0 (accurate for tiny x: sin keeps its relative precision).
double ArcSinc(double x) { return x == 0.0 ? 1.0 : std::sin(x) / x; }

// The bounds the root finder and the minimiser use, for h(t) = |d(t)|^2 with
// d(t) = arc(t) - b(t): |d'| <= L = |speed| + |b1 - b0| and
// |h''| = 2 |d'|^2 + 2 d . arc'' <= M = 2 L^2 + 2 (|d(0)| + L) |speed omega|
// (|arc''| = |speed omega|, b'' = 0, |d(t)| <= |d(0)| + L t).
struct DistanceBound {
  double lipschitz = 0.0;  // L
  double curvature = 0.0;  // M
};

DistanceBound BoundFor(const Arc& arc, const Vec2& b0, const Vec2& b1) {
  DistanceBound b;
  b.lipschitz = std::abs(arc.speed) + (b1 - b0).norm();
  b.curvature = 2.0 * b.lipschitz * b.lipschitz +
                2.0 * ((arc.start - b0).norm() + b.lipschitz) * std::abs(arc.speed * arc.omega);
  return b;
}

// h(t) = |d(t)|^2 and h'(t).
struct ArcSample {
  double h;
  double dh;
};
ArcSample SampleAt(const Arc& arc, const Vec2& b0, const Vec2& b1, double t) {
  const Vec2 d = arc.At(t) - (b0 + (b1 - b0) * t);
  const Vec2 dd = arc.VelocityAt(t) - (b1 - b0);
  return ArcSample{d.squaredNorm(), 2.0 * d.dot(dd)};
}

// The smallest h over [0, 1] by branch and bound: on [a, a + w] the bound
// M gives h >= min(h(a), h(a) + h'(a) w - M w^2 / 2) (a concave quadratic
// below h is smallest at an end), so intervals whose bound is above the
// best value seen are dropped.
// An interval [a, a + w] of t with its sample at a, and the bound above on
// h over it (MinSquaredDistance's and ArcProvablyClear's branch and bound).
struct ArcInterval {
  double a, w;
  ArcSample s;
  double LowerBound(double curvature) const { return std::min(s.h, s.h + s.dh * w - 0.5 * curvature * w * w); }
};

double MinSquaredDistance(const Arc& arc, const Vec2& b0, const Vec2& b1, double curvature) {
  constexpr double kTolerance = 1e-18;  // on h: 1e-9 on the distance near 0
  const ArcSample s0 = SampleAt(arc, b0, b1, 0.0), s1 = SampleAt(arc, b0, b1, 1.0);
  double best = std::min(s0.h, s1.h);
  std::vector<ArcInterval> open{{0.0, 1.0, s0}};
  while (!open.empty()) {
    const ArcInterval i = open.back();
    open.pop_back();
    if (i.LowerBound(curvature) >= best - std::max(kTolerance, 2e-9 * std::sqrt(best)) || i.w < 1e-12) continue;
    const double m = i.a + 0.5 * i.w;
    const ArcSample sm = SampleAt(arc, b0, b1, m);
    best = std::min(best, sm.h);
    open.push_back({m, 0.5 * i.w, sm});
    open.push_back({i.a, 0.5 * i.w, i.s});
  }
  return best;
}

// The interval of t in [a, b] where lo < f(t) < hi, f monotone on [a, b]:
// {begin, end}, empty when begin >= end. Ends found by bisection.
struct Span {
  double begin, end;
};
template <typename F>
double Crossing(const F& f, double a, double b, double level, bool increasing) {
  // f(a) on the near side of level, f(b) on the far side.
  for (int k = 0; k < 200 && b - a > 1e-15; ++k) {
    const double m = 0.5 * (a + b);
    if ((f(m) > level) == increasing) b = m; else a = m;
  }
  return increasing ? b : a;  // the side where the strict inequality holds
}
template <typename F>
Span InsideSpan(const F& f, double a, double b, double lo, double hi) {
  const double fa = f(a), fb = f(b);
  if (fa == fb) {
    const double fm = f(0.5 * (a + b));
    return lo < fm && fm < hi ? Span{a, b} : Span{1, 0};
  }
  const bool up = fb > fa;
  // For an increasing f, begin where f passes lo and end where it passes
  // hi; for a decreasing one the reverse.
  double begin = a, end = b;
  if (up) {
    if (fb <= lo || fa >= hi) return Span{1, 0};
    if (fa <= lo) begin = Crossing(f, a, b, lo, true);
    if (fb >= hi) end = Crossing(f, a, b, hi, true);
  } else {
    if (fa <= lo || fb >= hi) return Span{1, 0};
    if (fa >= hi) begin = Crossing([&](double t) { return -f(t); }, a, b, -hi, true);
    if (fb <= lo) end = Crossing([&](double t) { return -f(t); }, a, b, -lo, true);
  }
  return Span{begin, end};
}

// The first t in [0, 1] at which arc's centre lies in the open box
// (lo, hi); pieces are t intervals on which both coordinates are monotone.
double FirstInBox(const Arc& arc, const std::vector<double>& cuts, const Vec2& lo, const Vec2& hi) {
  const auto x = [&](double t) { return arc.At(t).x(); };
  const auto y = [&](double t) { return arc.At(t).y(); };
  for (size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double a = cuts[k], b = cuts[k + 1];
    const Span sx = InsideSpan(x, a, b, lo.x(), hi.x());
    if (!(sx.begin < sx.end)) continue;
    const Span sy = InsideSpan(y, a, b, lo.y(), hi.y());
    const double begin = std::max(sx.begin, sy.begin), end = std::min(sx.end, sy.end);
    if (begin < end) return begin;
  }
  return kArcInf;
}

// 0, 1 and the t in (0, 1) where a coordinate turns (heading a multiple of
// pi / 2), sorted: between two cuts x(t) and y(t) are monotone.
std::vector<double> MonotoneCuts(const Arc& arc) {
  std::vector<double> cuts{0.0, 1.0};
  if (arc.omega != 0.0) {
    const double h0 = arc.HeadingAt(0.0), h1 = arc.HeadingAt(1.0);
    const double lo = std::min(h0, h1), hi = std::max(h0, h1);
    for (double k = std::ceil(lo / (kArcPi / 2)); k * (kArcPi / 2) < hi; k += 1.0) {
      const double t = (k * (kArcPi / 2) - arc.heading) / arc.omega;
      if (t > 0.0 && t < 1.0) cuts.push_back(t);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  return cuts;
}

}  // namespace

Vec2 Arc::At(double t) const {
  if (t == 0.0) return start;  // what the formula gives, without its sine and cosine
  // Chord length speed t sinc(omega t / 2) along the mean heading.
  const double half = 0.5 * omega * t;
  const double chord = speed * t * ArcSinc(half);
  const double mean = heading + half;
  return start + chord * Vec2(std::cos(mean), std::sin(mean));
}

Vec2 Arc::VelocityAt(double t) const {
  const double h = HeadingAt(t);
  return speed * Vec2(std::cos(h), std::sin(h));
}

Arc Arc::Piece(double t0, double t1) const {
  const double w = t1 - t0;
  return Arc{At(t0), HeadingAt(t0), speed * w, omega * w};
}

SweptContact SweepArcCircle(const Arc& arc, const Vec2& b0, const Vec2& b1, double contact_distance) {
  if (arc.straight()) return SweepCircles(arc.At(0.0), arc.At(1.0), b0, b1, contact_distance);
  const DistanceBound bound = BoundFor(arc, b0, b1);
  SweptContact result;
  result.min_distance = std::sqrt(MinSquaredDistance(arc, b0, b1, bound.curvature));
  if (result.min_distance >= contact_distance + kArcContactTolerance) return result;
  // Conservative advancement on g = h - R^2: from t with g(t) >= 0 the
  // bound g(t + s) >= g + g' s - M s^2 / 2 keeps g positive until that
  // quadratic's positive root, so no step passes over a contact.
  const double r2 = contact_distance * contact_distance;
  const double tolerance = 2.0 * contact_distance * kArcContactTolerance;  // on g
  double t = 0.0;
  for (int k = 0; k < 1'000'000 && t <= 1.0; ++k) {
    const ArcSample s = SampleAt(arc, b0, b1, t);
    const double g = s.h - r2;
    if (g < tolerance) {
      result.hit = true;
      result.time = t;
      return result;
    }
    const double m = bound.curvature;
    t += (s.dh + std::sqrt(s.dh * s.dh + 2.0 * m * g)) / m;
  }
  // Out of iterations without a verdict (never seen): report the contact,
  // which errs towards a crash rather than a miss.
  if (t <= 1.0) result.hit = true, result.time = t;
  return result;
}

bool ArcProvablyClear(const Arc& arc, const Vec2& b0, const Vec2& b1, double contact_distance) {
  // Branch and bound as in MinSquaredDistance, but to a fixed level: an
  // interval is done once its lower bound is above it, and any sample below
  // it ends the proof. Above that level SweepArcCircle's best sample, which
  // is no less than the true minimum, leaves min_distance above the contact
  // distance plus its tolerance (one tolerance spare for rounding).
  if (arc.straight()) return false;  // SweepCircles' closed form is cheaper
  const double level = std::pow(contact_distance + 2.0 * kArcContactTolerance, 2);
  const double curvature = BoundFor(arc, b0, b1).curvature;
  const ArcSample s0 = SampleAt(arc, b0, b1, 0.0);
  if (s0.h <= level || SampleAt(arc, b0, b1, 1.0).h <= level) return false;
  ArcInterval open[64];
  int count = 0;
  open[count++] = {0.0, 1.0, s0};
  while (count > 0) {
    const ArcInterval i = open[--count];
    if (i.LowerBound(curvature) > level) continue;
    if (i.w < 1e-6 || count + 2 > 64) return false;  // too close to call cheaply
    const double m = i.a + 0.5 * i.w;
    const ArcSample sm = SampleAt(arc, b0, b1, m);
    if (sm.h <= level) return false;
    open[count++] = {m, 0.5 * i.w, sm};
    open[count++] = {i.a, 0.5 * i.w, i.s};
  }
  return true;
}

SweptHit SweepArcStatic(const Arc& arc, double r, int width, int height,
                        const std::function<bool(int, int)>& is_static) {
  if (arc.straight()) return SweepDiskStatic(arc.At(0.0), arc.At(1.0), r, width, height, is_static);
  assert(std::abs(arc.omega) <= kArcPi + 1e-12);
  const std::vector<double> cuts = MonotoneCuts(arc);
  double first = kArcInf;
  // The border: the centre closer than r to a side.
  const double w = width, h = height;
  first = std::min(first, FirstInBox(arc, cuts, Vec2(-kArcInf, -kArcInf), Vec2(r, kArcInf)));
  first = std::min(first, FirstInBox(arc, cuts, Vec2(w - r, -kArcInf), Vec2(kArcInf, kArcInf)));
  first = std::min(first, FirstInBox(arc, cuts, Vec2(-kArcInf, -kArcInf), Vec2(kArcInf, r)));
  first = std::min(first, FirstInBox(arc, cuts, Vec2(-kArcInf, h - r), Vec2(kArcInf, kArcInf)));
  // Cells near the arc: its extent is spanned by the centre at the cuts.
  Vec2 lo = arc.At(0.0), hi = lo;
  for (double t : cuts) lo = lo.cwiseMin(arc.At(t)), hi = hi.cwiseMax(arc.At(t));
  const auto clamp_x = [&](double v) { return std::clamp(static_cast<int>(std::floor(v)), 0, width - 1); };
  const auto clamp_y = [&](double v) { return std::clamp(static_cast<int>(std::floor(v)), 0, height - 1); };
  for (int y = clamp_y(lo.y() - r); y <= clamp_y(hi.y() + r); ++y) {
    for (int x = clamp_x(lo.x() - r); x <= clamp_x(hi.x() + r); ++x) {
      if (!is_static(x, y)) continue;
      // The open rounded box: two crossed open rectangles and four corner disks.
      first = std::min(first, FirstInBox(arc, cuts, Vec2(x - r, y), Vec2(x + 1 + r, y + 1)));
      first = std::min(first, FirstInBox(arc, cuts, Vec2(x, y - r), Vec2(x + 1, y + 1 + r)));
      for (int corner = 0; corner < 4; ++corner) {
        const Vec2 c(x + (corner & 1), y + (corner >> 1));
        const SweptContact hit = SweepArcCircle(arc, c, c, r);
        if (hit.hit) first = std::min(first, hit.time);
      }
    }
  }
  SweptHit result;
  if (first <= 1.0) result.hit = true, result.time = first;
  return result;
}

}  // namespace dynav
