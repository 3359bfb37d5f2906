#include "sim/true_obstacle_future.h"

#include "dynav/simulation.h"
#include "physics/physics_world.h"

namespace dynav {

TrueObstacleFuture::TrueObstacleFuture(const WorldDef& world, int run_index)
    : physics_(std::make_unique<PhysicsWorld>(world, PlaceObstacles(world, run_index))),
      substeps_(world.physics.substeps) {
  future_.substeps = substeps_;
  physics_->GetObstacles(&states_);
  for (const ObstacleState& o : states_) future_.radii.push_back(o.radius);
  centres_.resize(states_.size());
  for (size_t i = 0; i < states_.size(); ++i) centres_[i] = states_[i].position;
  future_.AddBoundary(centres_);
}

TrueObstacleFuture::~TrueObstacleFuture() = default;

void TrueObstacleFuture::ExtendTo(int ticks) {
  // The run's own step: dt = 1 / substeps, as Simulation::Advance takes it.
  const double dt = 1.0 / substeps_;
  while (future_.ticks() < ticks) {
    for (int s = 0; s < substeps_; ++s) {
      physics_->Step(dt);
      physics_->GetObstacles(&states_);
      for (size_t i = 0; i < states_.size(); ++i) centres_[i] = states_[i].position;
      future_.AddBoundary(centres_);
    }
  }
}

}  // namespace dynav
