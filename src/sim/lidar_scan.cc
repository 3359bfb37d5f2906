#include "sim/lidar_scan.h"

#include <algorithm>
#include <cmath>

#include "collision/ray_cast.h"

namespace dynav {
namespace {

constexpr double kLidarTwoPi = 6.283185307179586;

}  // namespace

void CastLidar(const SensorPose& pose, int beams, const ArenaDef& arena, const std::vector<ObstacleState>& obstacles,
               LidarScan* scan) {
  const bool circle = pose.half_angle >= 0.5 * kLidarTwoPi;
  scan->wraps = circle && beams > 1;
  scan->spacing = circle ? kLidarTwoPi / beams : beams > 1 ? 2.0 * pose.half_angle / (beams - 1) : 0.0;
  scan->first_angle = beams > 1 ? pose.heading - (circle ? 0.5 * kLidarTwoPi : pose.half_angle) : pose.heading;
  scan->ranges.assign(static_cast<size_t>(beams), pose.range);
  scan->foreground.assign(static_cast<size_t>(beams), 0);
  scan->hit.assign(static_cast<size_t>(beams), -1);
  const Vec2& c = pose.centre;
  // Obstacles first, each over the beams of its angular extent only (a
  // disk of radius r at centre distance d spans asin(r / d) either side).
  for (size_t i = 0; i < obstacles.size(); ++i) {
    const ObstacleState& o = obstacles[i];
    const Vec2 to = o.position - c;
    const double d = to.norm();
    if (!(d - o.radius < pose.range)) continue;
    int lo = 0, hi = beams - 1;
    if (d > o.radius && scan->spacing > 0.0) {
      const double half = std::asin(o.radius / d);
      // The extent's first angle, from beam 0's direction.
      double from = std::remainder(std::atan2(to.y(), to.x()) - pose.heading, kLidarTwoPi) - half +
                    (pose.heading - scan->first_angle);
      if (circle) from -= kLidarTwoPi * std::floor(from / kLidarTwoPi);
      // One beam of slack either side: RayDiskEntry decides.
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
    for (int k = lo; k <= hi; ++k) {
      const int beam = ((k % beams) + beams) % beams;
      const double angle = scan->Angle(beam);
      const RayEntry entry = RayDiskEntry(c, Vec2(std::cos(angle), std::sin(angle)), o.position, o.radius);
      if (entry.hit && entry.distance < scan->ranges[beam]) {
        scan->ranges[beam] = entry.distance;
        scan->hit[beam] = static_cast<int>(i);
      }
    }
  }
  // Then the map along each beam, no farther than the obstacle's return:
  // a cell or the border at or before it is the return, and background.
  for (int beam = 0; beam < beams; ++beam) {
    const double angle = scan->Angle(beam);
    const Vec2 u(std::cos(angle), std::sin(angle));
    double& range = scan->ranges[beam];
    double wall = RayBorderExit(c, u, arena.width, arena.height);
    const RayEntry cell = RayCellsEntry(c, u, std::min(range, wall), arena);
    if (cell.hit) wall = std::min(wall, cell.distance);
    if (wall <= range) {
      range = std::min(wall, pose.range);
      scan->hit[beam] = -1;
    } else {
      scan->foreground[beam] = scan->hit[beam] >= 0 ? 1 : 0;
    }
  }
}

}  // namespace dynav
