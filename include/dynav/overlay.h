// What a planner draws besides its command and path: named overlays that
// frames, dynav render and Python show without knowing which planner made
// them (docs/EMBEDDING.md, "Overlays and counters").
#pragma once

#include <string>
#include <vector>

#include "dynav/geometry.h"

namespace dynav {

// A polyline in arena units, e.g. where a planner expects an obstacle to go;
// end_radius > 0 adds a ring of that radius at its last point.
struct OverlayPath {
  std::vector<Vec2> points;
  double end_radius = 0.0;
};

struct OverlayDisk {
  Vec2 centre = Vec2::Zero();
  double radius = 0.0;
};

enum class OverlayKind {
  kCells,  // shaded grid cells
  kPaths,  // dashed polylines
  kDisks,  // rings just outside disks
};

// "cells", "paths", "disks".
const char* OverlayKindName(OverlayKind kind);

// One overlay: a legend label and the shapes of its kind (the other two
// lists stay empty). A planner hands out each of its overlays on every tick,
// empty ones included, so that a frame's legend names what the planner
// draws even on a tick it draws nothing.
struct Overlay {
  std::string label;
  OverlayKind kind = OverlayKind::kCells;
  std::vector<Cell> cells;
  std::vector<OverlayPath> paths;
  std::vector<OverlayDisk> disks;
};

}  // namespace dynav
