// The Box2D side of a run: walls, static cells and obstacles.
//
// The robot is not a body here: it never pushes an obstacle, and its
// crashes are found by exact swept tests (src/collision), so leaving it out
// keeps the obstacles' motion the same whatever the robot does (a body that
// moves, even a sensor, changes Box2D's broad-phase tree and with it the
// order contacts are solved in; docs/MODEL.md, "Pairing").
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
  // and one dynamic circle per obstacle. A crowd's agents (a world whose
  // obstacles.behaviour is not ballistic) meet only the static geometry,
  // inelastically, never each other: how agents keep apart is their
  // steering model's business (docs/MODEL.md, "Crowds").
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

  // Advances Box2D by dt ticks (one substep).
  void Step(double dt);
  // Sets every obstacle's velocity, in id order: a crowd's agents steer
  // (sim/crowd_steering.h) before each step.
  void SetVelocities(const std::vector<Vec2>& velocities);

  // Total kinetic energy of the obstacles (density 1, so mass = pi r^2).
  double ObstacleKineticEnergy() const;
  // Sum over the run's steps of the energy the projection restored, as a
  // fraction of the starting energy (docs/MODEL.md, "Energy").
  double EnergyCorrected() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dynav
