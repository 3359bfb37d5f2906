#include "sim/lidar_scan.h"

#include <algorithm>
#include <cmath>

#include "collision/ray_cast.h"

namespace dynav {
namespace {

constexpr double kLidarTwoPi = 6.283185307179586;
constexpr double kHalfDiagonal = 0.7071067811865476;  // a cell's circumradius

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
  // The beams from lo to hi (one of slack either side) that may pass
  // within the angular extent [mid - half, mid + half] (radians).
  const auto beams_of = [&](double mid, double half, auto visit) {
    int lo = 0, hi = beams - 1;
    if (scan->spacing > 0.0 && half < 0.5 * kLidarTwoPi) {
      // The extent's first angle, from beam 0's direction.
      double from = std::remainder(mid - pose.heading, kLidarTwoPi) - half + (pose.heading - scan->first_angle);
      if (circle) from -= kLidarTwoPi * std::floor(from / kLidarTwoPi);
      lo = static_cast<int>(std::floor(from / scan->spacing)) - 1;
      hi = static_cast<int>(std::ceil((from + 2.0 * half) / scan->spacing)) + 1;
      if (!circle) {
        lo = std::max(lo, 0);
        hi = std::min(hi, beams - 1);
      } else if (hi - lo >= beams) {
        lo = 0;
        hi = beams - 1;
      }
    }
    for (int k = lo; k <= hi; ++k) visit(((k % beams) + beams) % beams);
  };
  // The map first: the border along every beam, then each blocked cell
  // within range over the beams of its angular extent (the angles of its
  // corners), with RayBoxEntry's closed box. Cells, not beams, are walked:
  // a cell's extent holds few beams, and a walk along each beam cost more.
  std::vector<double>& map = scan->map_ranges;
  map.resize(static_cast<size_t>(beams));
  for (int k = 0; k < beams; ++k)
    map[k] = std::min(pose.range, RayBorderExit(c, scan->directions[k], arena.width, arena.height));
  if (!arena.blocked.empty()) {
    const int x0 = std::max(0, static_cast<int>(std::floor(c.x() - pose.range)));
    const int x1 = std::min(arena.width - 1, static_cast<int>(std::floor(c.x() + pose.range)));
    const int y0 = std::max(0, static_cast<int>(std::floor(c.y() - pose.range)));
    const int y1 = std::min(arena.height - 1, static_cast<int>(std::floor(c.y() + pose.range)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        if (!arena.IsBlocked(Cell{x, y})) continue;
        const Vec2 lo(x, y), hi(x + 1, y + 1);
        const Vec2 nearest = c.cwiseMax(lo).cwiseMin(hi);
        if (!((nearest - c).norm() < pose.range)) continue;  // beyond every beam's range
        // The cell's extent, bounded by its circumscribed circle's (radius
        // sqrt(1/2)): one atan2 and one asin, not four atan2.
        const Vec2 middle = 0.5 * (lo + hi) - c;
        const double mid = std::atan2(middle.y(), middle.x());
        const double d = middle.norm();
        const double half = d > kHalfDiagonal ? std::asin(kHalfDiagonal / d) : 0.5 * kLidarTwoPi;
        beams_of(mid, half, [&](int beam) {
          const RayEntry entry = RayBoxEntry(c, scan->directions[beam], map[beam], lo, hi);
          if (entry.hit) map[beam] = std::min(map[beam], entry.distance);
        });
      }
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
