// How a crowd's agents steer: each Box2D step, every agent's velocity from
// its behaviour (ORCA or the social force, src/plan/orca.h and
// social_force.h) toward its goal; and what the crowd did, for the crowd's
// own figures (docs/MODEL.md, "Crowds").
#pragma once

#include <limits>
#include <vector>

#include "dynav/world_def.h"
#include "physics/physics_world.h"
#include "plan/line_segment.h"

namespace dynav {

struct CrowdStats {
  // The boundary (tick * substeps + k) at which each agent first came within
  // the arrival distance of its first goal; -1 while it has not.
  std::vector<int> arrival_boundary;
  // Each agent's path length, summed over the steps until that arrival.
  std::vector<double> path_length;
  // The smallest surface distance between two agents at any boundary so far
  // (negative: they overlapped); infinity with fewer than two agents.
  double min_separation = std::numeric_limits<double>::infinity();
};

class CrowdSteering {
 public:
  // agents: where they start and go (sim/crowd_placement.h).
  CrowdSteering(const WorldDef& world, std::vector<AgentSpec> agents);

  // The velocities for the step of dt ticks from the states at a boundary,
  // in id order. robot: the robot as the agents see it (a passive disk they
  // avoid), or nullptr when they do not (sees_robot false).
  void Steer(const std::vector<ObstacleState>& states, double dt, const ObstacleState* robot,
             std::vector<Vec2>* velocities);
  // The states at boundary b, after a step (and at 0): arrivals, new goals,
  // path lengths and separation.
  void Observe(const std::vector<ObstacleState>& states, int boundary);

  const CrowdStats& stats() const { return stats_; }
  const std::vector<AgentSpec>& agents() const { return agents_; }
  bool AllArrived() const { return arrived_count_ == static_cast<int>(goals_.size()); }

 private:
  Vec2 PreferredVelocity(size_t i, const Vec2& position) const;

  const WorldDef& world_;
  std::vector<AgentSpec> agents_;
  std::vector<Vec2> goals_;       // the current goal of each agent
  std::vector<bool> stopped_;     // on_arrival stop: arrived, standing
  std::vector<LineSegment> walls_;  // the border and the static cells' outline
  std::vector<Vec2> last_positions_;
  int arrived_count_ = 0;
  CrowdStats stats_;
};

}  // namespace dynav
