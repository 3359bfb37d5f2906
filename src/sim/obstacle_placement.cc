// Initial obstacles of a run: the explicit list, or seeded random placement.
#include <algorithm>
#include <cmath>

#include "base/number_format.h"
#include "dynav/input_error.h"
#include "dynav/simulation.h"
#include "base/random.h"
#include "sim/crowd_placement.h"

namespace dynav {
namespace {

constexpr int kPlacementAttempts = 100000;
constexpr double kTwoPi = 6.283185307179586;

}  // namespace

std::vector<ObstacleSpec> PlaceObstacles(const WorldDef& world, int run_index) {
  const ObstaclesDef& def = world.obstacles;
  if (def.has_list) return def.list;
  if (def.IsCrowd()) {
    // Agents start standing: their steering sets their velocities.
    std::vector<ObstacleSpec> starts;
    for (const AgentSpec& a : PlaceAgents(world, run_index)) starts.push_back(ObstacleSpec{a.start, Vec2::Zero(), a.radius});
    return starts;
  }

  Random random(RunSeed(world.seed, static_cast<std::uint64_t>(run_index)));
  const double r = def.radius;
  const double keep_out = def.spawn_clearance + r;
  const Vec2 start = CellCentre(world.robot.start), goal = CellCentre(world.robot.goal);
  std::vector<ObstacleSpec> placed;
  for (int i = 0; i < def.count; ++i) {
    bool found = false;
    for (int attempt = 0; attempt < kPlacementAttempts && !found; ++attempt) {
      // Two statements, so every compiler draws in the same order: C++ leaves
      // the order of a call's arguments open (gcc went right to left, clang
      // left to right). y first keeps the numbers gcc always gave.
      const double y = random.Uniform(r, world.arena.height - r);
      const double x = random.Uniform(r, world.arena.width - r);
      const Vec2 p(x, y);
      if ((p - start).norm() < keep_out || (p - goal).norm() < keep_out) continue;
      if (world.arena.DiskOverlapsBlocked(p, r)) continue;
      found = std::none_of(placed.begin(), placed.end(), [&](const ObstacleSpec& o) {
        return (o.position - p).norm() < o.radius + r;
      });
      if (found) placed.push_back(ObstacleSpec{p, Vec2::Zero(), r});
    }
    if (!found) {
      const std::string radius = FormatSignificant(r, 6);
      throw InputError(world.source_path,
                       "cannot place obstacle " + std::to_string(i + 1) + " of " +
                           std::to_string(def.count) + " (radius " + radius +
                           ") in free space for run " + std::to_string(run_index) +
                           ": too many or too large obstacles for the arena");
    }
    const double heading = kTwoPi * random.Uniform();
    // Uniform speeds lie in (0, max_speed]: 1 - U is in (0, 1].
    const double speed =
        def.speed == SpeedMode::kFixed ? def.max_speed : def.max_speed * (1.0 - random.Uniform());
    placed.back().velocity = speed * Vec2(std::cos(heading), std::sin(heading));
  }
  return placed;
}

}  // namespace dynav
