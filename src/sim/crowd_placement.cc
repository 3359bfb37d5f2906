// The crowd scenarios: the ORCA paper's and CrowdNav's circle crossing,
// CrowdNav's square crossing, and listed agents.
#include "sim/crowd_placement.h"

#include <cmath>
#include <string>

#include "base/random.h"
#include "dynav/input_error.h"

namespace dynav {
namespace {

constexpr int kAgentPlacementAttempts = 100000;
constexpr double kFullTurn = 6.283185307179586;
// Random placements keep agents this much further apart than touching,
// start from start and goal from goal (CrowdNav's discomfort distance).
constexpr double kAgentSpawnGap = 0.2;

struct Layout {
  const WorldDef& world;
  Vec2 centre;
  double r;        // the agents' radius
  double keep_out; // from the robot's start and goal centres
  Vec2 robot_start, robot_goal;

  bool ClearOfRobot(const Vec2& p) const {
    return (p - robot_start).norm() >= keep_out && (p - robot_goal).norm() >= keep_out;
  }
  bool Free(const Vec2& p) const {
    const ArenaDef& arena = world.arena;
    return p.x() >= r && p.y() >= r && p.x() <= arena.width - r && p.y() <= arena.height - r &&
           !arena.DiskOverlapsBlocked(p, r);
  }
  // Whether p keeps the gap from every agent's point chosen by which.
  bool ApartFrom(const std::vector<AgentSpec>& placed, const Vec2& p, bool goals) const {
    for (const AgentSpec& a : placed)
      if (((goals ? a.goal : a.start) - p).norm() < a.radius + r + kAgentSpawnGap) return false;
    return true;
  }
};

[[noreturn]] void NoRoom(const WorldDef& world, int agent, int run_index) {
  throw InputError(world.source_path, "cannot place agent " + std::to_string(agent + 1) + " of " +
                                          std::to_string(world.obstacles.count) + " for run " +
                                          std::to_string(run_index) +
                                          ": too many or too large agents for the scenario, or the robot's start "
                                          "or goal too near it (obstacles.spawn_clearance)");
}

// The ORCA paper's circle: evenly spaced, turned by one random angle per
// run, drawn again while an agent's start or goal comes too near the robot's.
std::vector<AgentSpec> EvenCircle(const Layout& layout, Random* random, int run_index) {
  const ObstaclesDef& o = layout.world.obstacles;
  const double radius = o.crowd.radius;
  for (int attempt = 0; attempt < kAgentPlacementAttempts; ++attempt) {
    const double turn = kFullTurn * random->Uniform();
    std::vector<AgentSpec> agents;
    bool clear = true;
    for (int i = 0; i < o.count && clear; ++i) {
      const double angle = turn + kFullTurn * i / o.count;
      const Vec2 offset = radius * Vec2(std::cos(angle), std::sin(angle));
      const AgentSpec a{layout.centre + offset, layout.centre - offset, layout.r};
      clear = layout.ClearOfRobot(a.start) && layout.ClearOfRobot(a.goal) && layout.Free(a.start) &&
              layout.Free(a.goal);
      agents.push_back(a);
    }
    if (clear) return agents;
  }
  NoRoom(layout.world, 0, run_index);
}

// CrowdNav's circle crossing: a random angle per agent, the start moved by
// up to preferred_speed / 2 along each axis, the goal its antipode.
std::vector<AgentSpec> RandomCircle(const Layout& layout, Random* random, int run_index) {
  const ObstaclesDef& o = layout.world.obstacles;
  std::vector<AgentSpec> agents;
  for (int i = 0; i < o.count; ++i) {
    bool found = false;
    for (int attempt = 0; attempt < kAgentPlacementAttempts && !found; ++attempt) {
      const double angle = kFullTurn * random->Uniform();
      const double nx = (random->Uniform() - 0.5) * o.crowd.preferred_speed;
      const double ny = (random->Uniform() - 0.5) * o.crowd.preferred_speed;
      const Vec2 offset = o.crowd.radius * Vec2(std::cos(angle), std::sin(angle)) + Vec2(nx, ny);
      const AgentSpec a{layout.centre + offset, layout.centre - offset, layout.r};
      found = layout.ClearOfRobot(a.start) && layout.ClearOfRobot(a.goal) && layout.Free(a.start) &&
              layout.Free(a.goal) && layout.ApartFrom(agents, a.start, false) && layout.ApartFrom(agents, a.goal, true);
      if (found) agents.push_back(a);
    }
    if (!found) NoRoom(layout.world, i, run_index);
  }
  return agents;
}

// CrowdNav's square crossing: a start on a random side of the square's
// vertical midline, the goal anywhere on the other side; the square's side
// is twice crowd.radius.
std::vector<AgentSpec> SquareCrossing(const Layout& layout, Random* random, int run_index) {
  const ObstaclesDef& o = layout.world.obstacles;
  const double half = o.crowd.radius;
  std::vector<AgentSpec> agents;
  for (int i = 0; i < o.count; ++i) {
    const double side = random->Uniform() < 0.5 ? -1.0 : 1.0;
    AgentSpec a{Vec2::Zero(), Vec2::Zero(), layout.r};
    bool found = false;
    for (int attempt = 0; attempt < kAgentPlacementAttempts && !found; ++attempt) {
      const double x = random->Uniform() * half * side;
      const double y = (random->Uniform() - 0.5) * 2.0 * half;
      a.start = layout.centre + Vec2(x, y);
      found = layout.ClearOfRobot(a.start) && layout.Free(a.start) && layout.ApartFrom(agents, a.start, false);
    }
    if (!found) NoRoom(layout.world, i, run_index);
    found = false;
    for (int attempt = 0; attempt < kAgentPlacementAttempts && !found; ++attempt) {
      const double x = -random->Uniform() * half * side;
      const double y = (random->Uniform() - 0.5) * 2.0 * half;
      a.goal = layout.centre + Vec2(x, y);
      found = layout.ClearOfRobot(a.goal) && layout.Free(a.goal) && layout.ApartFrom(agents, a.goal, true);
    }
    if (!found) NoRoom(layout.world, i, run_index);
    agents.push_back(a);
  }
  return agents;
}

}  // namespace

std::vector<AgentSpec> PlaceAgents(const WorldDef& world, int run_index) {
  const ObstaclesDef& o = world.obstacles;
  const CrowdDef& crowd = o.crowd;
  if (crowd.scenario == CrowdScenario::kAgents) return crowd.agents;
  const Layout layout{world,
                      crowd.has_centre ? crowd.centre : Vec2(world.arena.width / 2.0, world.arena.height / 2.0),
                      o.radius,
                      o.spawn_clearance + o.radius,
                      CellCentre(world.robot.start),
                      CellCentre(world.robot.goal)};
  Random random(RunSeed(world.seed, static_cast<std::uint64_t>(run_index)));
  if (crowd.scenario == CrowdScenario::kSquareCrossing) return SquareCrossing(layout, &random, run_index);
  if (crowd.placement == CrowdPlacement::kRandom) return RandomCircle(layout, &random, run_index);
  return EvenCircle(layout, &random, run_index);
}

}  // namespace dynav
