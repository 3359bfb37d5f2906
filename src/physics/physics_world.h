// The Box2D side of a run: walls, static cells, obstacles and the robot.
//
// Box2D types stay inside physics_world.cc; the rest of dynav sees obstacle
// ids (indices) and plain geometry.
#pragma once

#include <memory>
#include <vector>

#include "dynav/geometry.h"
#include "dynav/world_def.h"

namespace dynav {

struct ObstacleState {
  Vec2 position = Vec2::Zero();
  Vec2 velocity = Vec2::Zero();  // units per tick
  double radius = 0.0;
};

// Box2D's sequential contact solver does not keep the kinetic energy of a
// disk struck while it touches a wall or a third disk (docs/MODEL.md,
// "Energy"); beyond this fraction of the starting energy, Step restores it.
inline constexpr double kEnergyProjectionTolerance = 1e-4;

class PhysicsWorld {
 public:
  // Builds the arena walls or, on a map, the outline of its static cells,
  // one dynamic circle per obstacle and the robot (a kinematic sensor at the
  // start cell centre).
  // Every step that leaves the obstacles' kinetic energy further than
  // projection_tolerance (a fraction) from its starting value is projected
  // back onto it; tests pass infinity to see Box2D's own result.
  PhysicsWorld(const WorldDef& world, const std::vector<ObstacleSpec>& obstacles,
               double projection_tolerance = kEnergyProjectionTolerance);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  int obstacle_count() const;
  // Positions and velocities of every obstacle, in id order.
  void GetObstacles(std::vector<ObstacleState>* out) const;

  // Places the robot at position moving with velocity (units per tick) for
  // the steps that follow.
  void SetRobot(const Vec2& position, const Vec2& velocity);
  Vec2 robot_position() const;

  // Advances Box2D by dt ticks (one substep).
  void Step(double dt);

  // Whether Box2D reports the robot sensor overlapping any obstacle now.
  bool RobotTouchingObstacle() const;

  // Total kinetic energy of the obstacles (density 1, so mass = pi r^2).
  double ObstacleKineticEnergy() const;
  // Sum over the run's steps of the energy the projection restored, as a
  // fraction of the starting energy (docs/MODEL.md, "Energy").
  double EnergyCorrected() const;

  // Number of closed outlines the map's static space was traced into.
  int static_loop_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dynav
