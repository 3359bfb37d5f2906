// The lidar's scan (docs/MODEL.md, "Sensing", lidar): beams spread over the
// field of view, each cast exactly against the obstacles' disks, the map's
// blocked cells and the arena's border.
#pragma once

#include <cstdint>
#include <vector>

#include "dynav/world_def.h"
#include "physics/physics_world.h"
#include "sim/sensor_pose.h"

namespace dynav {

struct LidarScan {
  double first_angle = 0.0;  // beam 0's direction, radians
  double spacing = 0.0;      // between neighbouring beams, radians
  bool wraps = false;        // a full circle: the last beam neighbours the first
  // Per beam: the distance to the first return, `range` when nothing lies
  // closer; whether the return is shorter than the map's own along the beam
  // (the border's and the blocked cells': background subtraction against
  // the known map, so only obstacles are foreground); and which obstacle
  // the beam hit, -1 for none (the truth, for frames and tests; the
  // estimate never reads it).
  std::vector<double> ranges;
  std::vector<std::uint8_t> foreground;
  std::vector<int> hit;
  // The beams' unit directions, and those of the last few headings (the
  // trigonometry was a fifth of a scan's cost).
  std::vector<Vec2> directions;
  struct Directions {
    double first_angle = 0.0;
    double spacing = 0.0;
    std::vector<Vec2> directions;
  };
  std::vector<Directions> direction_cache;  // the last few headings'
  std::vector<double> map_ranges;  // scratch: the map's own range per beam

  int beams() const { return static_cast<int>(ranges.size()); }
  double Angle(int beam) const { return first_angle + spacing * beam; }
};

// Beam k points at heading - half_angle + k * spacing, spacing = 2 half_angle
// / (beams - 1) for a cone (both edges carry a beam; one beam points along
// the heading) and 2 pi / beams for a full circle.
void CastLidar(const SensorPose& pose, int beams, const ArenaDef& arena, const std::vector<ObstacleState>& obstacles,
               LidarScan* scan);

}  // namespace dynav
