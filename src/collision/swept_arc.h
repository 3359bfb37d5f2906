// Exact contact tests for a unicycle's motion: its centre follows a circular
// arc (speed and turn rate held over the tick), which the straight-segment
// tests of swept_circle.h and swept_box.h do not cover. docs/MODEL.md,
// "Continuous robots", proves the bound the moving-disk test relies on.
#pragma once

#include <functional>

#include "collision/swept_box.h"
#include "collision/swept_circle.h"
#include "dynav/geometry.h"

namespace dynav {

// The centre's path over t in [0, 1]: heading(t) = heading + omega t,
// position(t) = start + the integral of speed (cos, sin)(heading(s)) ds, in
// closed form. speed and omega are per unit of t.
struct Arc {
  Vec2 start = Vec2::Zero();
  double heading = 0.0;  // radians
  double speed = 0.0;
  double omega = 0.0;

  Vec2 At(double t) const;
  double HeadingAt(double t) const { return heading + omega * t; }
  Vec2 VelocityAt(double t) const;
  // The same motion over [t0, t1], reparametrised to [0, 1].
  Arc Piece(double t0, double t1) const;
  bool straight() const { return omega == 0.0; }
};

// The disk swept along arc against a disk moving from b0 to b1 while t goes
// 0 -> 1: first t at which the centre distance is below contact_distance,
// and the smallest centre distance over [0, 1] (to within 1e-9).
// A contact closer than kArcContactTolerance to grazing counts as a hit.
SweptContact SweepArcCircle(const Arc& arc, const Vec2& b0, const Vec2& b1, double contact_distance);
constexpr double kArcContactTolerance = 1e-9;  // on the centre distance

// True only when SweepArcCircle(arc, b0, b1, contact_distance) finds no
// contact, and cheaply: the same bound proves the centre distance at least
// contact_distance + 2 kArcContactTolerance over [0, 1], stopping as soon
// as it can. False means "not proven" (ask SweepArcCircle), not a contact;
// always false for a straight arc (SweepCircles' closed form is cheaper).
bool ArcProvablyClear(const Arc& arc, const Vec2& b0, const Vec2& b1, double contact_distance);

// The disk of radius r swept along arc against the outside of the arena and
// the cells (x, y) with is_static(x, y): the first t of overlap (touching is
// not overlapping). arc.omega must lie in [-pi, pi].
SweptHit SweepArcStatic(const Arc& arc, double r, int width, int height,
                        const std::function<bool(int, int)>& is_static);

}  // namespace dynav
