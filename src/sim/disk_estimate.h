// What a lidar's returns say about the obstacles (docs/MODEL.md, "Sensing",
// "The lidar's estimate"): neighbouring foreground beams grouped into
// clusters, a disk fitted to each.
#pragma once

#include <vector>

#include "dynav/geometry.h"
#include "sim/lidar_scan.h"
#include "sim/sensor_pose.h"

namespace dynav {

struct DiskEstimate {
  Vec2 centre = Vec2::Zero();
  double radius = 0.0;
  int first_beam = 0;  // the cluster: beams first_beam .. first_beam + beams - 1 (modulo the count when wrapping)
  int beams = 0;
};

// Clusters: runs of foreground beams whose neighbouring return points lie
// closer than an adaptive breakpoint distance (Borges and Aldon's, growing
// with the range), or than the gap a disk of max_radius leaves between the
// last two beams near its edge, where they meet it at a grazing angle
// (sqrt(2 max_radius range spacing)). Each cluster's disk is the algebraic least-squares circle
// (Kasa's) through its return points when it has three or more and the
// circle is plausible; otherwise the disk its angular width and nearest
// return imply.
void EstimateDisks(const SensorPose& pose, const LidarScan& scan, double max_radius, std::vector<DiskEstimate>* disks);

}  // namespace dynav
