// The obstacles' motion in one run, simulated once and read by everything
// that needs it: the tick loop (what the robot meets, what it senses) and
// the oracle (what it plans against). The robot is not in the physics world,
// so the course is a function of (world, seed, run) alone and every planner
// of a run meets it bit for bit (docs/MODEL.md, "Pairing").
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "dynav/obstacle_future.h"
#include "dynav/planner.h"
#include "dynav/world_def.h"
#include "physics/physics_world.h"
#include "sim/crowd_steering.h"

namespace dynav {

class ObstacleCourse : public ObstacleTruth {
 public:
  // Run run_index of world, its obstacles placed as PlaceObstacles places
  // them. Throws InputError when random placement finds no room. A course
  // that keeps its history ignores ForgetBefore, so that the run's planners
  // can play it one after another (SharedCourse).
  ObstacleCourse(const WorldDef& world, int run_index, bool keep_history = false);
  ~ObstacleCourse() override;

  int substeps() const { return substeps_; }
  // The obstacles at boundary b = tick * substeps + k, simulated as far as
  // needed. b must not precede the last ForgetBefore. Every tick the
  // simulation ends is checked by the energy guard (sim/energy_guard.h).
  void StatesAt(int boundary, std::vector<ObstacleState>* out);
  // Boundaries before b will not be asked for again (by this reader: a
  // course that keeps its history keeps them for the next).
  void ForgetBefore(int boundary);

  // ObstacleTruth: centres from the last ForgetBefore on.
  const ObstacleFuture& Cover(int ticks) override;

  // Where the robot moves in tick t: from position at velocity (units per
  // tick). Read only by a crowd that sees the robot (sees_robot true), whose
  // course then depends on the robot: the tick loop tells it each tick
  // before asking for the tick's states, and nothing may read further ahead.
  void SetRobotMotion(int tick, const Vec2& position, const Vec2& velocity, double radius);

  // A crowd's steering and figures; nullptr for ballistic obstacles.
  const CrowdSteering* crowd() const { return crowd_.get(); }
  // The last boundary simulated.
  int last_boundary() const { return last_boundary_; }

 private:
  void SimulateOneStep();

  std::unique_ptr<CrowdSteering> crowd_;  // before physics_: it places the agents
  std::unique_ptr<PhysicsWorld> physics_;
  std::string where_;  // "world W, run R", for the energy guard
  int substeps_;
  double initial_energy_ = 0.0;  // what the energy guard compares with
  int last_boundary_ = 0;  // the last boundary simulated
  // Centres (in future_) and velocities of every boundary kept, from
  // future_.first_boundary to the last simulated.
  ObstacleFuture future_;
  std::vector<Vec2> velocities_;
  std::vector<ObstacleState> scratch_;
  std::vector<Vec2> centres_;
  std::vector<Vec2> steered_;  // a crowd's velocities for the next step
  bool keep_history_;
  bool sees_robot_ = false;
  int robot_tick_ = -1;  // the tick of robot_from_, robot_velocity_
  Vec2 robot_from_ = Vec2::Zero(), robot_velocity_ = Vec2::Zero();
  double robot_radius_ = 0.0;
};

// The course of run run_index for every planner of the run to play in turn
// (RunBatch does): the obstacles are simulated once for the run instead of
// once per planner, and each planner reads the same boundaries it would have
// simulated itself, so nothing in any record changes. nullptr where it
// cannot be shared: a crowd that sees the robot moves with each planner's
// robot, and a course longer than kSharedCourseBytes is simulated per
// planner, which forgets what its run has passed.
constexpr double kSharedCourseBytes = 256.0 * 1024 * 1024;
std::shared_ptr<ObstacleCourse> SharedCourse(const WorldDef& world, int run_index);

}  // namespace dynav
