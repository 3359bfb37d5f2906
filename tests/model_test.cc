// The compiled model (include/dynav/model.h): compiled once, it gives every
// run what compiling per run gave; Reset(run) is a fresh run; the free
// shortest distance is the search's own.
#include "dynav/model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "dynav/batch.h"
#include "dynav/simulation.h"
#include "dynav/spl.h"
#include "dynav/world_loader.h"
#include "sim_fixtures.h"

namespace dynav {
namespace {

// Table I's world with a map (static cells that inflate) and all four planners.
WorldDef FourPlannerMapWorld() {
  WorldDef world = LoadWorld(DYNAV_SOURCE_DIR "/worlds/paper/table1-sparse.yaml");
  world.arena.blocked.assign(static_cast<size_t>(world.arena.width) * world.arena.height, 0);
  for (int y = 30; y < 60; ++y) world.arena.blocked[static_cast<size_t>(y) * world.arena.width + 50] = 1;
  return world;
}

TEST(ModelTest, OneModelForEveryRunGivesWhatAWorldPerRunGives) {
  const WorldDef world = FourPlannerMapWorld();
  const std::shared_ptr<const Model> model = Model::Compile(world);
  ASSERT_NE(model->space_time(), nullptr);
  for (const PlannerDef& planner : world.planners) {
    SCOPED_TRACE(planner.name);
    for (int run = 0; run < 4; ++run) testing::ExpectSameRun(SimulateRun(model, planner, run), SimulateRun(world, planner, run));
  }
}

TEST(ModelTest, TheStaticGridIsTheArenaInflatedAsASimulationSeesIt) {
  const WorldDef world = FourPlannerMapWorld();
  const std::shared_ptr<const Model> model = Model::Compile(world, false);
  EXPECT_EQ(model->space_time(), nullptr);
  EXPECT_TRUE(std::isnan(model->free_shortest_distance()));
  // A run without obstacles in its grid is the static grid, cell by cell.
  WorldDef empty = world;
  empty.obstacles.count = 0;
  const Simulation sim(empty, world.planners[0], 0);
  const PlanningGrid& grid = model->static_grid();
  ASSERT_EQ(grid.size(), sim.grid().size());
  int blocked = 0;
  for (int i = 0; i < grid.size(); ++i) {
    EXPECT_EQ(grid.At(i), sim.grid().At(i)) << i;
    blocked += grid.IsBlocked(i);
  }
  EXPECT_GE(blocked, 30);  // the wall's 30 cells at least
}

TEST(ModelTest, ResetIsAFreshRun) {
  const WorldDef world = testing::TableOneLike();
  const std::shared_ptr<const Model> model = Model::Compile(world, false);
  Simulation sim(model, world.planners[0], 0);
  for (int run : {5, 2, 5, 0}) {
    sim.Reset(run);
    const Simulation fresh(model, world.planners[0], run);
    EXPECT_EQ(sim.tick(), 0);
    EXPECT_EQ(sim.record().run, run);
    EXPECT_EQ(sim.record().seed, fresh.record().seed);
    ASSERT_EQ(sim.sensed().size(), fresh.sensed().size());
    for (size_t i = 0; i < sim.sensed().size(); ++i) EXPECT_EQ(sim.sensed()[i].position, fresh.sensed()[i].position);
    // Played the same way, both end alike.
    Simulation other(model, world.planners[0], run);
    while (!sim.done()) {
      sim.Step(MoveCommand{1, 1});
      other.Step(MoveCommand{1, 1});
    }
    testing::ExpectSameRun(sim.record(), other.record());
  }
}

TEST(ModelTest, FreeShortestDistanceIsTheCompiledOnesAndTheOctileWalk) {
  WorldDef world = testing::OpenArena(1);
  // From (1, 1) to (98, 98) in the open: 97 diagonal moves.
  EXPECT_NEAR(Model::Compile(world)->free_shortest_distance(), 97 * std::sqrt(2.0), 1e-3);
  EXPECT_EQ(FreeShortestDistance(world), Model::Compile(world)->free_shortest_distance());
}

// Threads share one model read-only: RunBatch on two workers gives what
// one worker gives (and ThreadSanitizer runs it in CI).
TEST(ModelTest, WorkersShareOneModel) {
  const WorldDef world = FourPlannerMapWorld();
  BatchOptions one, two;
  one.runs = two.runs = 6;
  one.jobs = 1;
  two.jobs = 2;
  const BatchResult a = RunBatch(world, one), b = RunBatch(world, two);
  ASSERT_EQ(a.records.size(), b.records.size());
  for (size_t i = 0; i < a.records.size(); ++i) testing::ExpectSameRun(a.records[i], b.records[i]);
}

}  // namespace
}  // namespace dynav
