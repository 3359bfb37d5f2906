// The outline of a map's static space as closed loops of cell corners: the
// shape Box2D needs to bounce obstacles off blocked cells without seams.
#pragma once

#include <vector>

#include "dynav/world_def.h"

namespace dynav {

// A corner of the cell grid: the point (x, y) in arena units.
struct GridCorner {
  int x = 0;
  int y = 0;
  friend bool operator==(GridCorner a, GridCorner b) { return a.x == b.x && a.y == b.y; }
};

// The boundary between free cells and solid space (blocked cells and
// everything outside the arena) as closed loops. Each loop runs with the solid
// side on its left and the free side on its right, and keeps only the corners
// where it turns, so a flat face is one segment however many cells it spans.
// Where two solid cells touch only at a corner, the loops touch there but do
// not cross.
std::vector<std::vector<GridCorner>> TraceStaticOutlines(const ArenaDef& arena);

}  // namespace dynav
