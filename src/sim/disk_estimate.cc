#include "sim/disk_estimate.h"

#include <algorithm>
#include <cmath>

namespace dynav {
namespace {

// Borges and Aldon's worst incidence angle and range noise: a surface seen
// at a shallower angle than this may break into two clusters.
constexpr double kBreakpointIncidence = 0.17453292519943295;  // 10 degrees
constexpr double kBreakpointNoise = 0.05;                     // units

Vec2 ReturnPoint(const SensorPose& pose, const LidarScan& scan, int beam) {
  return pose.centre + scan.ranges[beam] * scan.directions[beam];
}

// The largest gap between the return points of neighbouring beams of one
// surface at this range: Borges and Aldon's for a surface met at an angle
// above kBreakpointIncidence, and at least what the last beams before a
// disk's tangent leave (the beam at angle a inside the tangent enters a disk
// of radius R about sqrt(2 R range a) before the tangent point).
double Breakpoint(double range, double spacing, double max_radius) {
  const double incidence = std::max(kBreakpointIncidence, 2.0 * spacing);
  const double surface = range * std::sin(spacing) / std::sin(incidence - spacing);
  const double grazing = std::sqrt(2.0 * max_radius * range * spacing);
  return std::max(surface, grazing) + kBreakpointNoise;
}

// The disk a cluster's angular width implies: a disk at nearest range d
// spanning the full angle w has radius d sin(w/2) / (1 - sin(w/2)), its
// centre on the middle beam at d + radius.
DiskEstimate WidthDisk(const SensorPose& pose, const LidarScan& scan, int first, int count) {
  double nearest = scan.ranges[first];
  for (int j = 0; j < count; ++j) nearest = std::min(nearest, scan.ranges[(first + j) % scan.beams()]);
  const double half = std::min(0.5 * count * scan.spacing, 1.4);  // below pi/2
  const double s = std::sin(half);
  DiskEstimate disk;
  disk.radius = nearest * s / (1.0 - s);
  const double mid = scan.first_angle + scan.spacing * (first + 0.5 * (count - 1));
  disk.centre = pose.centre + (nearest + disk.radius) * Vec2(std::cos(mid), std::sin(mid));
  return disk;
}

// Kasa's circle through the points: with the points centred on their mean,
// x^2 + y^2 + D x + E y + F = 0 in least squares is a 2 x 2 system for D, E.
// False when the points are (nearly) on a line.
bool FitCircle(const std::vector<Vec2>& points, Vec2* centre, double* radius) {
  Vec2 mean = Vec2::Zero();
  for (const Vec2& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  double sxx = 0, sxy = 0, syy = 0, sxz = 0, syz = 0, sz = 0;
  for (const Vec2& p : points) {
    const Vec2 q = p - mean;
    const double z = q.squaredNorm();
    sxx += q.x() * q.x();
    sxy += q.x() * q.y();
    syy += q.y() * q.y();
    sxz += q.x() * z;
    syz += q.y() * z;
    sz += z;
  }
  const double det = sxx * syy - sxy * sxy;
  if (!(det > 1e-12 * (sxx + syy) * (sxx + syy))) return false;
  const double d = -(syy * sxz - sxy * syz) / det;
  const double e = -(sxx * syz - sxy * sxz) / det;
  const double f = -sz / static_cast<double>(points.size());
  const double r2 = 0.25 * (d * d + e * e) - f;
  if (!(r2 > 0.0)) return false;
  *centre = mean + Vec2(-0.5 * d, -0.5 * e);
  *radius = std::sqrt(r2);
  return std::isfinite(*radius);
}

DiskEstimate ClusterDisk(const SensorPose& pose, const LidarScan& scan, int first, int count) {
  const DiskEstimate width = WidthDisk(pose, scan, first, count);
  DiskEstimate disk = width;
  if (count >= 3) {
    std::vector<Vec2> points;
    double mean_range = 0.0;
    for (int j = 0; j < count; ++j) {
      const int beam = (first + j) % scan.beams();
      points.push_back(ReturnPoint(pose, scan, beam));
      mean_range += scan.ranges[beam] / count;
    }
    Vec2 centre;
    double radius;
    if (FitCircle(points, &centre, &radius)) {
      // Plausible: the returns lie on the circle's near side (the centre
      // beyond the nearest return), the points on it within the noise, and
      // no larger than a few times what the width says (a merged pair of
      // disks fits no circle well).
      double residual = 0.0;
      for (const Vec2& p : points) residual = std::max(residual, std::abs((p - centre).norm() - radius));
      const bool beyond = (centre - pose.centre).norm() > mean_range;
      if (beyond && residual <= kBreakpointNoise && radius <= 4.0 * width.radius + 1.0) {
        disk.centre = centre;
        disk.radius = radius;
      }
    }
  }
  disk.first_beam = first;
  disk.beams = count;
  return disk;
}

}  // namespace

void EstimateDisks(const SensorPose& pose, const LidarScan& scan, double max_radius, std::vector<DiskEstimate>* disks) {
  disks->clear();
  const int n = scan.beams();
  const auto joined = [&](int a, int b) {  // neighbouring beams a, b of one cluster
    return scan.foreground[a] && scan.foreground[b] &&
           (ReturnPoint(pose, scan, a) - ReturnPoint(pose, scan, b)).norm() <=
               Breakpoint(std::max(scan.ranges[a], scan.ranges[b]), scan.spacing, max_radius);
  };
  // Around a full circle, start where a cluster starts (after a break).
  int start = 0;
  if (scan.wraps) {
    while (start < n && joined((start + n - 1) % n, start)) ++start;
    if (start == n) start = 0;  // one cluster all around
  }
  for (int j = 0; j < n;) {
    const int beam = (start + j) % n;
    if (!scan.foreground[beam]) {
      ++j;
      continue;
    }
    int count = 1;
    while (j + count < n && joined((start + j + count - 1) % n, (start + j + count) % n)) ++count;
    disks->push_back(ClusterDisk(pose, scan, beam, count));
    j += count;
  }
}

}  // namespace dynav
