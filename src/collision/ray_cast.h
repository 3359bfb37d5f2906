// Rays against disks, axis-aligned boxes, a map's blocked cells and the
// arena's border: where a ray from a point first enters a shape (the
// sensors' visibility tests and the lidar's beams, src/sim/).
#pragma once

#include "dynav/geometry.h"
#include "dynav/world_def.h"

namespace dynav {

struct RayEntry {
  bool hit = false;
  double distance = 0.0;  // from the ray's origin to the first point inside (valid when hit)
};

// The ray origin + s * direction (direction of length 1, s >= 0) against the
// open disk |x - centre| < radius: the smallest s at which the ray's closure
// meets the disk's interior, 0 when the origin lies inside. A tangent ray
// meets no interior point: no hit.
RayEntry RayDiskEntry(const Vec2& origin, const Vec2& direction, const Vec2& centre, double radius);

// The same ray, up to max_distance, against the closed box [lo, hi]: the
// smallest s in [0, max_distance] at which it reaches the box. A ray along
// an edge or through a corner reaches it there.
RayEntry RayBoxEntry(const Vec2& origin, const Vec2& direction, double max_distance, const Vec2& lo,
                     const Vec2& hi);

// The same ray, from a point of the arena, up to max_distance, against the
// closed blocked cells of arena: the smallest s at which it reaches one.
// Walks the cells the ray crosses (Amanatides and Woo), so the cost grows
// with the distance, not the map; through a grid corner it also meets the
// two cells beside the corner. Each entry is computed as RayBoxEntry
// computes it for that cell, so the two agree bit for bit. (The lidar
// casts the other way round, cells over beams: src/sim/lidar_scan.cc.)
RayEntry RayCellsEntry(const Vec2& origin, const Vec2& direction, double max_distance, const ArenaDef& arena);

// Where the ray from a point of [0, width] x [0, height] leaves it.
double RayBorderExit(const Vec2& origin, const Vec2& direction, double width, double height);

}  // namespace dynav
