#include "sim/obstacle_course.h"

#include <cassert>
#include <limits>

#include "dynav/simulation.h"
#include "sim/crowd_placement.h"
#include "sim/energy_guard.h"

namespace dynav {

namespace {

std::unique_ptr<CrowdSteering> MakeCrowd(const WorldDef& world, int run_index) {
  if (!world.obstacles.IsCrowd()) return nullptr;
  return std::make_unique<CrowdSteering>(world, PlaceAgents(world, run_index));
}

// Agents' energy is not conserved (they steer), so their steps are never
// projected; ballistic obstacles' are (docs/MODEL.md, "Energy").
std::unique_ptr<PhysicsWorld> MakePhysics(const WorldDef& world, int run_index, const CrowdSteering* crowd) {
  if (!crowd) return std::make_unique<PhysicsWorld>(world, PlaceObstacles(world, run_index));
  std::vector<ObstacleSpec> starts;
  for (const AgentSpec& a : crowd->agents()) starts.push_back(ObstacleSpec{a.start, Vec2::Zero(), a.radius});
  return std::make_unique<PhysicsWorld>(world, starts, std::numeric_limits<double>::infinity());
}

}  // namespace

ObstacleCourse::ObstacleCourse(const WorldDef& world, int run_index, bool keep_history)
    : crowd_(MakeCrowd(world, run_index)),
      physics_(MakePhysics(world, run_index, crowd_.get())),
      where_("world " + world.name + ", run " + std::to_string(run_index)),
      substeps_(world.physics.substeps),
      keep_history_(keep_history) {
  sees_robot_ = crowd_ && world.obstacles.crowd.sees_robot;
  // The energy guard is for ballistic obstacles only.
  if (!crowd_) initial_energy_ = GuardedStartingEnergy(physics_->ObstacleKineticEnergy(), run_index);
  future_.substeps = substeps_;
  physics_->GetObstacles(&scratch_);
  for (const ObstacleState& o : scratch_) future_.radii.push_back(o.radius);
  centres_.resize(scratch_.size());
  for (size_t i = 0; i < scratch_.size(); ++i) {
    centres_[i] = scratch_[i].position;
    velocities_.push_back(scratch_[i].velocity);
  }
  future_.AddBoundary(centres_);
  if (crowd_) crowd_->Observe(scratch_, 0);
}

ObstacleCourse::~ObstacleCourse() = default;

void ObstacleCourse::SimulateOneStep() {
  // The step of every run: dt = 1 / substeps ticks. A crowd's agents first
  // steer from their states at its start (scratch_ holds them).
  if (crowd_) {
    ObstacleState robot;
    if (sees_robot_) {
      // The robot at this step's start, on its straight move of the tick.
      const int tick = last_boundary_ / substeps_;
      assert(tick == robot_tick_ && "a crowd that sees the robot is simulated only for the tick being played");
      const double into = static_cast<double>(last_boundary_ - tick * substeps_) / substeps_;
      robot = ObstacleState{robot_from_ + into * robot_velocity_, robot_velocity_, robot_radius_};
    }
    crowd_->Steer(scratch_, 1.0 / substeps_, sees_robot_ ? &robot : nullptr, &steered_);
    physics_->SetVelocities(steered_);
  }
  physics_->Step(1.0 / substeps_);
  physics_->GetObstacles(&scratch_);
  for (size_t i = 0; i < scratch_.size(); ++i) {
    centres_[i] = scratch_[i].position;
    velocities_.push_back(scratch_[i].velocity);
  }
  future_.AddBoundary(centres_);
  const int last = ++last_boundary_;
  if (crowd_) {
    crowd_->Observe(scratch_, last);
  } else if (last % substeps_ == 0) {
    CheckObstacleEnergy(initial_energy_, physics_->ObstacleKineticEnergy(),
                        [&] { return where_ + ", tick " + std::to_string(last / substeps_ - 1); });
  }
}

void ObstacleCourse::StatesAt(int boundary, std::vector<ObstacleState>* out) {
  while (last_boundary_ < boundary) SimulateOneStep();
  const size_t count = future_.radii.size();
  const size_t at = static_cast<size_t>(boundary - future_.first_boundary) * count;
  out->resize(count);
  for (size_t i = 0; i < count; ++i)
    (*out)[i] = ObstacleState{future_.positions[at + i], velocities_[at + i], future_.radii[i]};
}

void ObstacleCourse::ForgetBefore(int boundary) {
  if (keep_history_) return;
  // Erasing the front costs the whole buffer: only once the forgotten part
  // is at least as long as what is kept, so each boundary is moved O(1)
  // times however far ahead the oracle simulated.
  const size_t count = future_.radii.size();
  const size_t drop = static_cast<size_t>(boundary - future_.first_boundary) * count;
  if (drop == 0 || 2 * drop < future_.positions.size()) return;
  velocities_.erase(velocities_.begin(), velocities_.begin() + static_cast<std::ptrdiff_t>(drop));
  future_.DropBefore(boundary);
}

void ObstacleCourse::SetRobotMotion(int tick, const Vec2& position, const Vec2& velocity, double radius) {
  robot_tick_ = tick;
  robot_from_ = position;
  robot_velocity_ = velocity;
  robot_radius_ = radius;
}

const ObstacleFuture& ObstacleCourse::Cover(int ticks) {
  while (last_boundary_ < ticks * substeps_) SimulateOneStep();
  return future_;
}

std::shared_ptr<ObstacleCourse> SharedCourse(const WorldDef& world, int run_index) {
  if (world.obstacles.IsCrowd() && world.obstacles.crowd.sees_robot) return nullptr;
  // Centres and velocities of every boundary a run can reach.
  const double boundaries = (static_cast<double>(world.max_ticks) + 1.0) * world.physics.substeps + 1.0;
  const double bytes = boundaries * static_cast<double>(world.obstacles.AgentCount()) * 2.0 * sizeof(Vec2);
  if (bytes > kSharedCourseBytes) return nullptr;
  return std::make_shared<ObstacleCourse>(world, run_index, /*keep_history=*/true);
}

}  // namespace dynav
