// Where every obstacle is at each substep boundary of the ticks ahead: the
// motion a space-time search plans against (planner C's prediction, the
// oracle's true future). Between two boundaries an obstacle moves in a
// straight line, as Box2D moves it within a step.
#pragma once

#include <functional>
#include <vector>

#include "dynav/geometry.h"

namespace dynav {

struct ObstacleFuture {
  int substeps = 4;
  std::vector<double> radii;  // one per obstacle
  // Centres at boundaries first_boundary, first_boundary + 1, ... where
  // boundary b = tick * substeps + k (k = 0..substeps; the end of one tick
  // is the start of the next): positions[(b - first_boundary) * count + i].
  // A prediction starts at boundary 0; the run's true course drops the
  // boundaries its run has left behind.
  int first_boundary = 0;
  std::vector<Vec2> positions;

  int count() const { return static_cast<int>(radii.size()); }
  // Ticks covered: boundaries up to ticks() * substeps are stored. Without
  // obstacles every tick is covered.
  int ticks() const;
  const Vec2& At(int boundary, int obstacle) const {
    return positions[static_cast<size_t>(boundary - first_boundary) * radii.size() + obstacle];
  }
  // Appends one boundary: every obstacle's centre, in id order.
  void AddBoundary(const std::vector<Vec2>& centres);
  // Drops the boundaries before `boundary` (which must be stored).
  void DropBefore(int boundary);
};

// Makes future cover at least `ticks` ticks (when it can); a search calls it
// before it reads a tick. Empty when the future is already long enough.
using FutureExtender = std::function<void(int ticks)>;

}  // namespace dynav
