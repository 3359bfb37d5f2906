#include "sim/crowd_steering.h"

#include <algorithm>
#include <cmath>

#include "physics/static_outline.h"
#include "plan/orca.h"
#include "plan/social_force.h"
#include "world/world_limits.h"

namespace dynav {
namespace {

// The walls agents steer clear of: the arena's border, or on a map the
// outline of its static space (which includes the border).
std::vector<LineSegment> CrowdWalls(const ArenaDef& arena) {
  std::vector<LineSegment> walls;
  if (arena.blocked.empty()) {
    const double w = arena.width, h = arena.height;
    const Vec2 corners[4] = {Vec2(0, 0), Vec2(w, 0), Vec2(w, h), Vec2(0, h)};
    for (int i = 0; i < 4; ++i) walls.push_back(LineSegment{corners[i], corners[(i + 1) % 4]});
    return walls;
  }
  for (const std::vector<GridCorner>& loop : TraceStaticOutlines(arena))
    for (size_t i = 0; i < loop.size(); ++i) {
      const GridCorner& a = loop[i];
      const GridCorner& b = loop[(i + 1) % loop.size()];
      walls.push_back(LineSegment{Vec2(a.x, a.y), Vec2(b.x, b.y)});
    }
  return walls;
}

OrcaParams ToOrcaParams(const CrowdOrcaDef& def) {
  OrcaParams p;
  p.neighbor_dist = def.neighbor_dist;
  p.max_neighbors = def.max_neighbors;
  p.time_horizon = def.time_horizon;
  p.time_horizon_obst = def.time_horizon_obst;
  return p;
}

SocialForceParams ToSocialForceParams(const CrowdSocialForceDef& def) {
  SocialForceParams p;
  p.tau = def.tau;
  p.V0 = def.V0;
  p.sigma = def.sigma;
  p.delta_t = def.delta_t;
  p.U0 = def.U0;
  p.R = def.R;
  p.phi = def.phi;
  p.c = def.c;
  return p;
}

// Beyond this many sigma past touching (plus b's look-ahead) a neighbour's
// repulsion is below exp(-30) of its strength at contact: left out.
constexpr double kSocialCutoffSigmas = 30.0;

}  // namespace

CrowdSteering::CrowdSteering(const WorldDef& world, std::vector<AgentSpec> agents)
    : world_(world), agents_(std::move(agents)), walls_(CrowdWalls(world.arena)) {
  for (const AgentSpec& a : agents_) {
    goals_.push_back(a.goal);
    last_positions_.push_back(a.start);
  }
  stopped_.assign(agents_.size(), false);
  stats_.arrival_boundary.assign(agents_.size(), -1);
  stats_.path_length.assign(agents_.size(), 0.0);
}

// Toward the goal at preferred_speed, slower within one tick's travel of
// it (so it is reached, not overshot): RVO2's examples' rule.
Vec2 CrowdSteering::PreferredVelocity(size_t i, const Vec2& position) const {
  if (stopped_[i]) return Vec2::Zero();
  const Vec2 d = goals_[i] - position;
  const double distance = d.norm();
  const double speed = world_.obstacles.crowd.preferred_speed;
  return distance > speed ? Vec2(d * (speed / distance)) : d;
}

void CrowdSteering::Steer(const std::vector<ObstacleState>& states, double dt, const ObstacleState* robot,
                          std::vector<Vec2>* velocities) {
  const ObstaclesDef& o = world_.obstacles;
  const size_t n = states.size();
  velocities->resize(n);
  if (o.behaviour == ObstacleBehaviour::kOrca) {
    std::vector<OrcaAgent> agents(n);
    for (size_t i = 0; i < n; ++i)
      agents[i] = OrcaAgent{states[i].position, states[i].velocity, PreferredVelocity(i, states[i].position),
                            states[i].radius, o.max_speed, true};
    // The robot does not run ORCA: agents take the whole avoidance of it.
    if (robot) agents.push_back(OrcaAgent{robot->position, robot->velocity, robot->velocity, robot->radius,
                                          robot->velocity.norm(), false});
    const std::vector<Vec2> v = OrcaVelocities(agents, walls_, ToOrcaParams(o.crowd.orca), dt);
    std::copy(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n), velocities->begin());
    return;
  }
  const SocialForceParams base = ToSocialForceParams(o.crowd.social_force);
  std::vector<SocialAgent> everyone(n);
  for (size_t i = 0; i < n; ++i) everyone[i] = SocialAgent{states[i].position, states[i].velocity, states[i].radius};
  if (robot) everyone.push_back(SocialAgent{robot->position, robot->velocity, robot->radius});
  std::vector<SocialAgent> near;
  for (size_t i = 0; i < n; ++i) {
    const SocialAgent& a = everyone[i];
    near.clear();
    for (size_t j = 0; j < everyone.size(); ++j) {
      const SocialAgent& b = everyone[j];
      if (j == i) continue;
      const double reach = a.radius + b.radius + b.velocity.norm() * base.delta_t + kSocialCutoffSigmas * base.sigma;
      if ((a.position - b.position).squaredNorm() < reach * reach) near.push_back(b);
    }
    const Vec2 pref = PreferredVelocity(i, a.position);
    SocialForceParams p = base;
    p.v0 = pref.norm();  // the desired speed, lower within a tick of the goal
    const Vec2 e = p.v0 > 0.0 ? Vec2(pref / p.v0) : Vec2::Zero();
    // One explicit Euler step of the paper's equation, the speed capped.
    Vec2 v = a.velocity + dt * SocialForce(a, e, near, walls_, p);
    if (v.norm() > o.max_speed) v *= o.max_speed / v.norm();
    (*velocities)[i] = v;
  }
}

void CrowdSteering::Observe(const std::vector<ObstacleState>& states, int boundary) {
  const CrowdDef& crowd = world_.obstacles.crowd;
  for (size_t i = 0; i < states.size(); ++i) {
    const Vec2& p = states[i].position;
    if (stats_.arrival_boundary[i] < 0) stats_.path_length[i] += (p - last_positions_[i]).norm();
    last_positions_[i] = p;
    if ((goals_[i] - p).norm() >= ArrivalDistance(crowd, states[i].radius)) continue;
    if (stats_.arrival_boundary[i] < 0) {
      stats_.arrival_boundary[i] = boundary;
      ++arrived_count_;
    }
    if (crowd.on_arrival == ArrivalRule::kStop) {
      stopped_[i] = true;
    } else {
      // Back and forth between start and goal.
      goals_[i] = goals_[i] == agents_[i].goal ? agents_[i].start : agents_[i].goal;
    }
  }
  // Pairwise: a few hundred agents at most in the shipped worlds.
  for (size_t i = 0; i < states.size(); ++i)
    for (size_t j = i + 1; j < states.size(); ++j) {
      const double gap = (states[i].position - states[j].position).norm() - states[i].radius - states[j].radius;
      stats_.min_separation = std::min(stats_.min_separation, gap);
    }
}

}  // namespace dynav
