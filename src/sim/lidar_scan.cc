#include "sim/lidar_scan.h"

#include <algorithm>
#include <cmath>

#include "collision/ray_cast.h"

namespace dynav {
namespace {

constexpr double kLidarTwoPi = 6.283185307179586;
constexpr double kHalfDiagonal = 0.7071067811865476;  // a cell's circumradius
// Rounding allowances: an angle's is far above atan2's, asin's and the
// beams' directions' errors (about 1e-15 radians), a distance's far above
// a norm's and a slab division's (about 1e-13 units at range 1000).
constexpr double kAngleSlack = 1e-9;
constexpr double kDistanceSlack = 1e-9;

// Calls visit(cell) for the arena's cells in square rings about centre
// (Chebyshev distance 0, 1, ..., rings), nearest rings first.
template <typename Visit>
void ForEachCellInRings(const ArenaDef& arena, const Cell& centre, int rings, Visit visit) {
  const auto row = [&](int y, int x0, int x1) {
    if (y < 0 || y >= arena.height) return;
    for (int x = std::max(x0, 0); x <= std::min(x1, arena.width - 1); ++x) visit(Cell{x, y});
  };
  const auto column = [&](int x, int y0, int y1) {
    if (x < 0 || x >= arena.width) return;
    for (int y = std::max(y0, 0); y <= std::min(y1, arena.height - 1); ++y) visit(Cell{x, y});
  };
  if (arena.Contains(centre)) visit(centre);
  for (int r = 1; r <= rings; ++r) {
    row(centre.y - r, centre.x - r, centre.x + r);
    row(centre.y + r, centre.x - r, centre.x + r);
    column(centre.x - r, centre.y - r + 1, centre.y + r - 1);
    column(centre.x + r, centre.y - r + 1, centre.y + r - 1);
  }
}

}  // namespace

void CastLidar(const SensorPose& pose, int beams, const ArenaDef& arena, const std::vector<ObstacleState>& obstacles,
               LidarScan* scan) {
  const bool circle = pose.half_angle >= 0.5 * kLidarTwoPi;
  scan->wraps = circle && beams > 1;
  scan->spacing = circle ? kLidarTwoPi / beams : beams > 1 ? 2.0 * pose.half_angle / (beams - 1) : 0.0;
  scan->first_angle = beams > 1 ? pose.heading - (circle ? 0.5 * kLidarTwoPi : pose.half_angle) : pose.heading;
  // The grid robot's heading takes at most nine values (eight moves and
  // toward the goal): their beams' directions are computed once.
  auto cached = std::find_if(scan->direction_cache.begin(), scan->direction_cache.end(), [&](const auto& entry) {
    return entry.first_angle == scan->first_angle && entry.spacing == scan->spacing &&
           entry.directions.size() == static_cast<size_t>(beams);
  });
  if (cached == scan->direction_cache.end()) {
    if (scan->direction_cache.size() >= 9) scan->direction_cache.erase(scan->direction_cache.begin());
    LidarScan::Directions entry{scan->first_angle, scan->spacing, {}};
    for (int k = 0; k < beams; ++k) entry.directions.push_back(Vec2(std::cos(scan->Angle(k)), std::sin(scan->Angle(k))));
    scan->direction_cache.push_back(std::move(entry));
    cached = scan->direction_cache.end() - 1;
  }
  scan->directions = cached->directions;
  scan->ranges.assign(static_cast<size_t>(beams), pose.range);
  scan->foreground.assign(static_cast<size_t>(beams), 0);
  scan->hit.assign(static_cast<size_t>(beams), -1);
  const Vec2& c = pose.centre;
  // Visits the beams whose directions lie in the angular extent [mid -
  // half, mid + half] (radians) of a shape. Beam k lies k * spacing after
  // beam 0, so the extent, taken from beam 0 modulo 2 pi, is [from, from +
  // 2 half] and, where that passes 2 pi, its wrapped part 2 pi lower (a full
  // circle's last beams, or a wide cone's beams on the far side of its
  // blind sector). kAngleSlack either side absorbs the angles' rounding, so
  // no beam that meets the shape is left out.
  const auto beams_of = [&](double mid, double half, auto visit) {
    if (!(scan->spacing > 0.0) || half >= 0.5 * kLidarTwoPi) {
      for (int k = 0; k < beams; ++k) visit(k);
      return;
    }
    double from = mid - half - scan->first_angle;
    from -= kLidarTwoPi * std::floor(from / kLidarTwoPi);
    const auto visit_between = [&](double start, double end) {
      const int lo = std::max(0, static_cast<int>(std::ceil((start - kAngleSlack) / scan->spacing)));
      const int hi = std::min(beams - 1, static_cast<int>(std::floor((end + kAngleSlack) / scan->spacing)));
      for (int k = lo; k <= hi; ++k) visit(k);
    };
    visit_between(from, from + 2.0 * half);
    if (from + 2.0 * half + kAngleSlack >= kLidarTwoPi) visit_between(from - kLidarTwoPi, from + 2.0 * half - kLidarTwoPi);
  };
  // The map first: the border along every beam, then each blocked cell
  // within range over the beams of its angular extent, in rings about the
  // robot so that a cell behind nearer returns is skipped beam by beam. Cells,
  // not beams, are walked: a cell's extent holds few beams, and a walk
  // along each beam cost more.
  std::vector<double>& map = scan->map_ranges;
  map.resize(static_cast<size_t>(beams));
  for (int k = 0; k < beams; ++k)
    map[k] = std::min(pose.range, RayBorderExit(c, scan->directions[k], arena.width, arena.height));
  if (!arena.blocked.empty()) {
    const Cell centre_cell{static_cast<int>(std::floor(c.x())), static_cast<int>(std::floor(c.y()))};
    // Ring r's cells lie at least r - 1 from the robot: rings past range + 1
    // hold no cell within range.
    const int rings = static_cast<int>(std::min<double>(std::ceil(pose.range) + 1.0, arena.width + arena.height));
    ForEachCellInRings(arena, centre_cell, rings, [&](const Cell& cell) {
      if (!arena.IsBlocked(cell)) return;
      const Vec2 lo(cell.x, cell.y), hi(cell.x + 1, cell.y + 1);
      const double nearest = (c.cwiseMax(lo).cwiseMin(hi) - c).norm();
      if (!(nearest < pose.range)) return;  // beyond every beam's range
      // The cell's extent, bounded by its circumscribed circle's (radius
      // sqrt(1/2)): one atan2 and one asin, not four atan2.
      const Vec2 middle = 0.5 * (lo + hi) - c;
      const double mid = std::atan2(middle.y(), middle.x());
      const double d = middle.norm();
      const double half = d > kHalfDiagonal ? std::asin(kHalfDiagonal / d) : 0.5 * kLidarTwoPi;
      // A beam already ending before the cell's nearest point cannot enter
      // it sooner (the margin is far above the rounding of both distances).
      const double skip_below = nearest - kDistanceSlack;
      beams_of(mid, half, [&](int beam) {
        if (map[beam] < skip_below) return;
        const RayEntry entry = RayBoxEntry(c, scan->directions[beam], map[beam], lo, hi);
        if (entry.hit) map[beam] = std::min(map[beam], entry.distance);
      });
    });
  }
  // Then the obstacles, each over the beams of its angular extent (a disk
  // of radius r at centre distance d spans asin(r / d) either side); a
  // return nearer than the map's is foreground.
  for (size_t i = 0; i < obstacles.size(); ++i) {
    const ObstacleState& o = obstacles[i];
    const Vec2 to = o.position - c;
    const double d = to.norm();
    if (!(d - o.radius < pose.range)) continue;
    const double half = d > o.radius ? std::asin(o.radius / d) : 0.5 * kLidarTwoPi;
    beams_of(std::atan2(to.y(), to.x()), half, [&](int beam) {
      const RayEntry entry = RayDiskEntry(c, scan->directions[beam], o.position, o.radius);
      if (entry.hit && entry.distance < scan->ranges[beam]) {
        scan->ranges[beam] = entry.distance;
        scan->hit[beam] = static_cast<int>(i);
      }
    });
  }
  for (int k = 0; k < beams; ++k) {
    if (map[k] <= scan->ranges[k]) {
      scan->ranges[k] = map[k];
      scan->hit[k] = -1;
    } else {
      scan->foreground[k] = 1;
    }
  }
}

}  // namespace dynav
