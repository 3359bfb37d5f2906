// A plain picture of one moment of a run, built by the simulation and drawn
// by render/. It holds copies, never the physics world, so building frames
// needs no GL and drawing them needs no Box2D.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dynav/geometry.h"
#include "dynav/overlay.h"

namespace dynav {

struct FrameObstacle {
  Vec2 position = Vec2::Zero();
  double radius = 1.5;
  std::vector<Vec2> trail;  // earlier centres, oldest first
  // A crowd agent's goal now (docs/MODEL.md, "Crowds"); ballistic obstacles
  // have none.
  bool has_goal = false;
  Vec2 goal = Vec2::Zero();
};

// What the robot's sensor covered this tick (docs/MODEL.md, "Sensing"):
// the field of view (a wedge, a circle at 360 degrees), a lidar's beams
// (the robot to each return) and what the planner got, drawn as rings
// beside the true disks. The default disk sensor without noise shows none.
struct FrameSensor {
  bool shown = false;
  Vec2 centre = Vec2::Zero();
  double heading = 0.0;     // radians
  double half_angle = 0.0;  // radians; pi for a full circle
  double range = 0.0;
  std::vector<Vec2> beam_ends;                  // a lidar's returns (or its range), one per beam
  std::vector<std::uint8_t> beam_foreground;    // per beam: an obstacle's return
  std::vector<OverlayDisk> estimates;           // the sensed obstacles the planner got
};

struct FrameSnapshot {
  // Arena and static cells (row-major, y up: static_cells[y * width + x]).
  int width = 100;
  int height = 100;
  std::vector<std::uint8_t> static_cells;  // empty: no static cells

  std::vector<FrameObstacle> obstacles;

  // Robot: its path so far (cell centres, start first) and its disk now.
  std::vector<Vec2> robot_path;
  Vec2 robot_position = Vec2::Zero();
  double robot_radius = 0.5;
  // A continuous robot's heading (BodySample::heading), radians from +x,
  // drawn as a pointer from its disk; the grid robot's frames have none.
  bool robot_heading_shown = false;
  double robot_heading = 0.0;
  Cell start;
  Cell goal;

  // The robot's local scope (cells reachable this tick, Chebyshev radius
  // v_max around it).
  int scope_radius = 1;
  // The plan of this tick, robot cell first (may be empty).
  std::vector<Cell> planned_path;
  // The planner's own overlays of this tick (dynav/overlay.h), each named in
  // the legend; the final frame keeps their labels and drops their shapes.
  std::vector<Overlay> overlays;
  // The sensor of this tick; the final frame shows none.
  FrameSensor sensor;

  // Labels.
  std::string world_name;
  std::string planner_name;
  int run = 0;
  int tick = 0;
  // "running", or for the final frame "reached", "crashed" or "timeout":
  // that frame draws the obstacles where they were when the run ended.
  std::string outcome;
};

}  // namespace dynav
