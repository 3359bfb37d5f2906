#include "sim/obstacle_course.h"

#include "dynav/simulation.h"
#include "sim/energy_guard.h"

namespace dynav {

ObstacleCourse::ObstacleCourse(const WorldDef& world, int run_index)
    : physics_(std::make_unique<PhysicsWorld>(world, PlaceObstacles(world, run_index))),
      where_("world " + world.name + ", run " + std::to_string(run_index)),
      substeps_(world.physics.substeps) {
  initial_energy_ = GuardedStartingEnergy(physics_->ObstacleKineticEnergy(), run_index);
  future_.substeps = substeps_;
  physics_->GetObstacles(&scratch_);
  for (const ObstacleState& o : scratch_) future_.radii.push_back(o.radius);
  centres_.resize(scratch_.size());
  for (size_t i = 0; i < scratch_.size(); ++i) {
    centres_[i] = scratch_[i].position;
    velocities_.push_back(scratch_[i].velocity);
  }
  future_.AddBoundary(centres_);
}

ObstacleCourse::~ObstacleCourse() = default;

void ObstacleCourse::SimulateOneStep() {
  // The step of every run: dt = 1 / substeps ticks.
  physics_->Step(1.0 / substeps_);
  physics_->GetObstacles(&scratch_);
  for (size_t i = 0; i < scratch_.size(); ++i) {
    centres_[i] = scratch_[i].position;
    velocities_.push_back(scratch_[i].velocity);
  }
  future_.AddBoundary(centres_);
  const int last = ++last_boundary_;
  if (last % substeps_ == 0) {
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
  // Erasing the front costs the whole buffer: only once the forgotten part
  // is at least as long as what is kept, so each boundary is moved O(1)
  // times however far ahead the oracle simulated.
  const size_t count = future_.radii.size();
  const size_t drop = static_cast<size_t>(boundary - future_.first_boundary) * count;
  if (drop == 0 || 2 * drop < future_.positions.size()) return;
  velocities_.erase(velocities_.begin(), velocities_.begin() + static_cast<std::ptrdiff_t>(drop));
  future_.DropBefore(boundary);
}

const ObstacleFuture& ObstacleCourse::Cover(int ticks) {
  while (last_boundary_ < ticks * substeps_) SimulateOneStep();
  return future_;
}

}  // namespace dynav
