// The space-time search of planner C and oracle O against a brute force over
// every move sequence on small random worlds, with the simulator's own
// collision tests written out here; and the oracle's true future against
// the obstacles of a run the robot takes part in.
#include "plan/space_time_search.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>

#include "collision/swept_box.h"
#include "collision/swept_circle.h"
#include "dynav/planner_registry.h"
#include "dynav/simulation.h"
#include "dynav/world_loader.h"
#include "sim/obstacle_course.h"

namespace dynav {
namespace {

// The best any sequence of moves does: the earliest arrival, else the most
// ticks survived (max_ticks: a timeout).
struct Best {
  bool reached = false;
  int ticks = 0;
};

class BruteForce {
 public:
  BruteForce(const WorldDef& world, const ObstacleFuture& future, double margin)
      : world_(world), future_(future), margin_(margin) {}

  Best Solve() {
    best_ = Best{};
    if (AtGoal(world_.robot.start)) return Best{true, 0};
    Visit(world_.robot.start, 0);
    return best_;
  }

 private:
  bool AtGoal(Cell c) const {
    return c == world_.robot.goal ||
           (CellCentre(c) - CellCentre(world_.robot.goal)).norm() < world_.robot.EffectiveGoalTolerance();
  }

  // Simulation::Advance's crash test, written out: the move swept against
  // the border and static cells, each substep against each obstacle.
  bool Crashes(Cell from, int vx, int vy, int tick) const {
    const ArenaDef& arena = world_.arena;
    const Vec2 p = CellCentre(from), v(vx, vy);
    const auto is_static = [&arena](int x, int y) { return arena.IsBlocked(Cell{x, y}); };
    if (SweepDiskStatic(p, p + v, world_.robot.radius, arena.width, arena.height, is_static).hit) return true;
    const int s_count = world_.physics.substeps;
    for (int s = 0; s < s_count; ++s) {
      for (int i = 0; i < future_.count(); ++i) {
        const double contact = future_.radii[i] + world_.robot.radius + margin_;
        if (SweepCircles(p + v * (double(s) / s_count), p + v * (double(s + 1) / s_count),
                         future_.At(tick * s_count + s, i), future_.At(tick * s_count + s + 1, i), contact)
                .hit)
          return true;
      }
    }
    return false;
  }

  void Visit(Cell at, int tick) {
    if (!best_.reached && tick > best_.ticks) best_.ticks = tick;
    if (tick == world_.max_ticks) return;
    // An arrival at best_.ticks is known: a longer sequence cannot beat it.
    if (best_.reached && tick + 1 >= best_.ticks) return;
    const int v = world_.robot.max_speed;
    for (int vx = -v; vx <= v; ++vx) {
      for (int vy = -v; vy <= v; ++vy) {
        const Cell to{at.x + vx, at.y + vy};
        if (!world_.arena.Contains(to) || Crashes(at, vx, vy, tick)) continue;
        if (AtGoal(to)) {
          if (!best_.reached || tick + 1 < best_.ticks) best_ = Best{true, tick + 1};
          continue;
        }
        Visit(to, tick + 1);
      }
    }
  }

  const WorldDef& world_;
  const ObstacleFuture& future_;
  double margin_;
  Best best_;
};

// A small world: 5-7 cells a side, now and then a few static cells, one or
// three obstacles of random size, speed and heading clear of the start.
WorldDef RandomSmallWorld(std::mt19937_64* rng) {
  auto uniform = [rng](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(*rng); };
  auto integer = [rng](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(*rng); };
  WorldDef world;
  world.name = "brute-force";
  world.arena.width = integer(5, 7);
  world.arena.height = integer(5, 7);
  world.robot.max_speed = integer(0, 3) == 0 ? 2 : 1;
  world.robot.radius = uniform(0.2, 0.5);
  world.max_ticks = world.robot.max_speed == 2 ? integer(2, 4) : integer(3, 6);
  world.physics.substeps = integer(1, 4);
  const auto random_cell = [&] { return Cell{integer(0, world.arena.width - 1), integer(0, world.arena.height - 1)}; };
  if (integer(0, 2) == 0) {
    world.arena.blocked.assign(static_cast<size_t>(world.arena.width) * world.arena.height, 0);
    for (int k = integer(1, 4); k > 0; --k) {
      const Cell c = random_cell();
      world.arena.blocked[static_cast<size_t>(c.y) * world.arena.width + c.x] = 1;
    }
  }
  do {
    world.robot.start = random_cell();
    world.robot.goal = random_cell();
  } while (world.arena.IsBlocked(world.robot.start) || world.arena.IsBlocked(world.robot.goal) ||
           std::max(std::abs(world.robot.start.x - world.robot.goal.x),
                    std::abs(world.robot.start.y - world.robot.goal.y)) < 2);
  world.obstacles.has_list = true;
  for (int n = integer(1, 3), tries = 0; static_cast<int>(world.obstacles.list.size()) < n && tries < 200; ++tries) {
    ObstacleSpec o;
    o.radius = uniform(0.3, 1.6);
    o.position = Vec2(uniform(o.radius, world.arena.width - o.radius), uniform(o.radius, world.arena.height - o.radius));
    const double heading = uniform(0.0, 6.283185307179586), speed = uniform(0.2, 1.9);
    o.velocity = speed * Vec2(std::cos(heading), std::sin(heading));
    bool clear = !world.arena.DiskOverlapsBlocked(o.position, o.radius) &&
                 (o.position - CellCentre(world.robot.start)).norm() > o.radius + world.robot.radius + 0.05;
    for (const ObstacleSpec& other : world.obstacles.list)
      clear &= (o.position - other.position).norm() > o.radius + other.radius;
    if (clear) world.obstacles.list.push_back(o);
  }
  return world;
}

// Replays the moves through the simulator: the run must end as the search
// said (reached on the arrival tick, or timed out, or crashed on the tick
// after the last move it found).
RunRecord Replay(const WorldDef& world, const std::vector<MoveCommand>& moves) {
  PlannerDef def;
  def.name = "O";
  Simulation sim(world, def, 0);
  for (size_t t = 0; !sim.done(); ++t) sim.Step(t < moves.size() ? moves[t] : MoveCommand{});
  return sim.record();
}

TEST(SpaceTimeSearchTest, AgreesWithBruteForceOverEveryMoveSequence) {
  constexpr int kWorlds = 270;  // 240 of them at margin 0, the oracle's
  std::mt19937_64 rng(20261215);
  int reached = 0, crashed = 0, timeouts = 0;
  for (int k = 0; k < kWorlds; ++k) {
    const WorldDef world = RandomSmallWorld(&rng);
    ObstacleCourse course(world, 0);
    const ObstacleFuture& truth = course.Cover(world.max_ticks);
    const double margin = k % 9 == 8 ? 0.25 : 0.0;
    const Best best = BruteForce(world, truth, margin).Solve();
    SpaceTimeSearch search(world);
    SpaceTimeQuery query;
    query.start = world.robot.start;
    query.horizon = world.max_ticks;
    query.margin = margin;
    const SpaceTimePath path = search.Search(truth, query);
    SCOPED_TRACE("world " + std::to_string(k));
    ASSERT_EQ(path.reached, best.reached);
    ASSERT_EQ(path.ticks, best.ticks);
    ASSERT_EQ(static_cast<int>(path.moves.size()), path.ticks);
    if (margin > 0.0) continue;
    const RunRecord record = Replay(world, path.moves);
    if (best.reached) {
      ++reached;
      EXPECT_EQ(record.outcome, Outcome::kReached);
      EXPECT_EQ(record.ticks, best.ticks);
    } else if (best.ticks == world.max_ticks) {
      ++timeouts;
      EXPECT_EQ(record.outcome, Outcome::kTimeout);
    } else {
      ++crashed;
      EXPECT_EQ(record.outcome, Outcome::kCrashed);
      EXPECT_EQ(record.ticks, best.ticks + 1);
    }
  }
  std::printf("%d worlds: %d reached, %d crashed, %d timed out (margin 0)\n", kWorlds, reached, crashed, timeouts);
  // The worlds cover every outcome.
  EXPECT_GT(reached, 20);
  EXPECT_GT(crashed, 5);
  EXPECT_GT(timeouts, 5);
}

// An obstacle that grazes the waiting robot (centre distance exactly
// r_o + r_r) touches it, which is no crash: the sweep settles such edge
// cells with the simulator's test.
TEST(SpaceTimeSearchTest, GrazingIsNoContact) {
  WorldDef world;
  world.arena.width = world.arena.height = 6;
  world.robot.start = Cell{1, 1};
  world.robot.goal = Cell{4, 4};
  world.physics.substeps = 1;
  ObstacleFuture future;
  future.substeps = 1;
  future.radii = {0.5};
  future.AddBoundary({Vec2(0.5, 2.5)});
  future.AddBoundary({Vec2(2.5, 2.5)});  // passes (1.5, 2.5), 1.0 above the robot's centre
  SpaceTimeSearch search(world);
  EXPECT_TRUE(search.MoveIsFree(future, Cell{1, 1}, 0, 0, 0.0));   // waiting: grazed
  EXPECT_FALSE(search.MoveIsFree(future, Cell{1, 1}, 0, 0, 0.01)); // with any margin: contact
  std::vector<float> stay(36, 1.0f);
  stay[1 * 6 + 1] = 0.0f;
  SpaceTimeQuery query;
  query.start = Cell{1, 1};
  query.horizon = 1;
  query.terminal_cost = &stay;
  const SpaceTimePath path = search.Search(future, query);
  ASSERT_EQ(path.ticks, 1);
  EXPECT_EQ(path.cells[1], (Cell{1, 1}));
  query.margin = 0.01;
  EXPECT_NE(search.Search(future, query).cells[1], (Cell{1, 1}));
}

// The robot is not in the physics world: a run's obstacles move the same,
// bit for bit, whatever it does, so a course simulated apart is the run's.
TEST(SpaceTimeSearchTest, TrueFutureIsTheRunsObstacleMotion) {
  const WorldDef world = LoadWorld(DYNAV_SOURCE_DIR "/worlds/paper/table4-dense.yaml");
  PlannerDef def = world.planners.front();  // A: it moves and crashes
  Simulation sim(world, def, 3);
  std::unique_ptr<Planner> planner = CreatePlanner(def);
  CostLayer cost(sim.grid().size());
  ObstacleCourse truth(world, 3);  // a second course of the same run
  std::vector<BodySample> samples;
  const int s_count = world.physics.substeps;
  int compared = 0;
  while (!sim.done()) {
    const int tick = sim.tick();
    const ObstacleFuture& future = truth.Cover(tick + 1);
    sim.Advance(planner->Plan(sim.grid(), sim.robot(), sim.sensed(), sim.goal(), &cost).command, &samples);
    for (const BodySample& b : samples) {
      if (b.is_robot) continue;
      ASSERT_EQ(b.position.x(), future.At(tick * s_count + b.substep, b.id).x());
      ASSERT_EQ(b.position.y(), future.At(tick * s_count + b.substep, b.id).y());
      ++compared;
    }
    sim.Sense();
  }
  EXPECT_GT(compared, 10 * 5 * 10);
}

}  // namespace
}  // namespace dynav
