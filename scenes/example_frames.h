// Synthetic FrameSnapshots shared by the render tests, the render benchmark
// and the example images in docs/images/: no physics, just closed-form motion.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "dynav/frame.h"

namespace dynav::examples {

// x bouncing elastically between lo and hi: a triangle wave.
inline double Bounce(double x, double lo, double hi) {
  const double span = hi - lo;
  double t = std::fmod(x - lo, 2 * span);
  if (t < 0) t += 2 * span;
  return lo + (t <= span ? t : 2 * span - t);
}

struct ExampleObstacle {
  Vec2 start;
  Vec2 velocity;
};

inline Vec2 ObstacleAt(const ExampleObstacle& o, double radius, int width, int height, int tick) {
  const Vec2 p = o.start + o.velocity * tick;
  return Vec2(Bounce(p.x(), radius, width - radius), Bounce(p.y(), radius, height - radius));
}

// A 100 x 100 arena with `count` obstacles (up to 10) crossing it, the robot
// walking the diagonal from (1, 1) one cell a tick, planner B shading the
// cells near it that face any approaching obstacle within 8 units. trail_length
// earlier centres are kept per obstacle.
inline FrameSnapshot MovingObstaclesFrame(int tick, int count = 5, int trail_length = 40) {
  static const ExampleObstacle kObstacles[] = {
      {{20, 70}, {0.9, -0.45}}, {{75, 25}, {-0.6, 0.8}},  {{50, 50}, {0.7, 0.7}},
      {{85, 80}, {-1.0, 0.1}},  {{30, 20}, {0.3, 0.95}},  {{60, 90}, {0.5, -0.85}},
      {{10, 40}, {0.95, 0.3}},  {{90, 55}, {-0.4, -0.9}}, {{40, 85}, {-0.8, -0.6}},
      {{65, 10}, {0.2, 1.0}},
  };
  FrameSnapshot frame;
  frame.world_name = "table1-sparse";
  frame.planner_name = "B";
  frame.run = 3;
  frame.tick = tick;
  frame.outcome = "running";
  frame.start = Cell{1, 1};
  frame.goal = Cell{98, 98};
  frame.scope_radius = 1;

  const int step = std::min(tick, 97);
  for (int i = 0; i <= step; ++i) frame.robot_path.push_back(Vec2(1.5 + i, 1.5 + i));
  frame.robot_position = frame.robot_path.back();
  frame.robot_path.pop_back();
  if (step == 97) frame.outcome = "reached";
  const Cell robot = CellAt(frame.robot_position);
  for (int i = 0; robot.x + i <= 98; ++i) frame.planned_path.push_back(Cell{robot.x + i, robot.y + i});

  Overlay shaded{"repulsion", OverlayKind::kCells};
  Overlay course{"on course", OverlayKind::kDisks};
  for (int k = 0; k < count && k < 10; ++k) {
    FrameObstacle obstacle;
    obstacle.radius = 1.5;
    obstacle.position = ObstacleAt(kObstacles[k], obstacle.radius, 100, 100, tick);
    for (int t = std::max(0, tick - trail_length); t < tick; ++t) {
      obstacle.trail.push_back(ObstacleAt(kObstacles[k], obstacle.radius, 100, 100, t));
    }
    const Vec2 velocity =
        obstacle.position - ObstacleAt(kObstacles[k], obstacle.radius, 100, 100, tick - 1);
    const Vec2 d = frame.robot_position - obstacle.position;
    if (d.dot(velocity) > 0 && d.norm() < 8) {
      course.disks.push_back(OverlayDisk{obstacle.position, obstacle.radius});
      // Cells within 3 of the robot on the obstacle's side.
      const Vec2 towards = obstacle.position - frame.robot_position;
      for (int dy = -3; dy <= 3; ++dy) {
        for (int dx = -3; dx <= 3; ++dx) {
          const Cell c{robot.x + dx, robot.y + dy};
          if (dx * towards.x() + dy * towards.y() > 0 && c.x >= 0 && c.y >= 0 && c.x < 100 &&
              c.y < 100) {
            shaded.cells.push_back(c);
          }
        }
      }
    }
    frame.obstacles.push_back(obstacle);
  }
  frame.overlays = {std::move(shaded), std::move(course)};
  return frame;
}

// A 64 x 48 map with static blocks, planner A, the robot crashed into an
// obstacle after a bent path.
inline FrameSnapshot StaticMapFrame() {
  FrameSnapshot frame;
  frame.width = 64;
  frame.height = 48;
  frame.static_cells.assign(64 * 48, 0);
  auto block = [&](int x0, int y0, int x1, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) frame.static_cells[y * 64 + x] = 1;
  };
  block(12, 0, 15, 30);
  block(28, 18, 31, 48);
  block(44, 8, 47, 40);
  block(47, 8, 58, 11);
  frame.world_name = "maze-demo";
  frame.planner_name = "A";
  frame.run = 7;
  frame.start = Cell{3, 3};
  frame.goal = Cell{60, 44};
  frame.scope_radius = 2;
  std::vector<Vec2> path;
  for (int y = 3; y <= 36; y += 2) path.push_back(Vec2(3.5, y + 0.5));
  for (int x = 5; x <= 21; x += 2) path.push_back(Vec2(x + 0.5, 36.5));
  for (int y = 34; y >= 10; y -= 2) path.push_back(Vec2(21.5, y + 0.5));
  for (int x = 23; x <= 37; x += 2) path.push_back(Vec2(x + 0.5, 10.5));
  frame.robot_position = path.back();
  path.pop_back();
  frame.robot_path = path;
  frame.tick = static_cast<int>(path.size());
  frame.outcome = "crashed";
  FrameObstacle hit;
  hit.position = Vec2(39.2, 11.6);
  hit.radius = 1.5;
  for (int t = 30; t > 0; --t) hit.trail.push_back(Vec2(39.2 + 0.2 * t, 11.6 - 0.3 * t));
  frame.obstacles.push_back(hit);
  FrameObstacle other;
  other.position = Vec2(20, 42);
  other.radius = 1.5;
  for (int t = 30; t > 0; --t) other.trail.push_back(Vec2(20 - 0.5 * t, 42 - 0.2 * t));
  frame.obstacles.push_back(other);
  return frame;
}

}  // namespace dynav::examples
