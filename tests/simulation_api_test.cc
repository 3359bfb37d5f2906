// The stepping API: a Simulation driven by hand is the run SimulateRun plays,
// and both SimulateRun and RunBatch play any planner a factory builds.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include "dynav/batch.h"
#include "dynav/simulation.h"
#include "sim_fixtures.h"

namespace dynav {
namespace {

// The runs.csv columns (planning time is wall clock and left out).
void ExpectSameRun(const RunRecord& a, const RunRecord& b) {
  EXPECT_EQ(a.world, b.world);
  EXPECT_EQ(a.planner, b.planner);
  EXPECT_EQ(a.run, b.run);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.outcome, b.outcome);
  EXPECT_EQ(a.crashed, b.crashed);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.moves, b.moves);
  EXPECT_EQ(a.ticks, b.ticks);
  EXPECT_EQ(a.distance, b.distance);
  EXPECT_EQ(a.min_clearance, b.min_clearance);
  EXPECT_EQ(a.crash_time, b.crash_time);
  EXPECT_EQ(a.repulsion_ticks, b.repulsion_ticks);
  EXPECT_EQ(a.hit, b.hit);
}

TEST(SimulationApiTest, SteppingByHandIsSimulateRun) {
  WorldDef world = testing::TableOneLike();
  world.obstacles.count = 20;
  for (const PlannerDef& def : world.planners) {
    for (int run = 0; run < 6; ++run) {
      const RunRecord expected = SimulateRun(world, def, run);
      Simulation sim(world, def, run);
      std::unique_ptr<Planner> planner = CreatePlanner(def);
      CostLayer cost(sim.grid().size());
      int repulsion = 0;
      int steps = 0;
      while (!sim.done()) {
        EXPECT_EQ(sim.tick(), steps);
        const PlanOutput plan = planner->Plan(sim.grid(), sim.robot(), sim.sensed(), sim.goal(), &cost);
        repulsion += plan.diagnostics.repulsion ? 1 : 0;
        const bool done = sim.Step(plan.command);
        ++steps;
        EXPECT_EQ(done, sim.done());
      }
      // The planner's own column, which SimulateRun counts from its plans.
      RunRecord record = sim.record();
      record.repulsion_ticks = repulsion;
      EXPECT_EQ(sim.tick(), expected.ticks);
      ExpectSameRun(record, expected);
    }
  }
}

// The head-on scene of simulation_test: contact at t = 14.15.
TEST(SimulationApiTest, DrivingStraightIntoAnObstacleEndsOnTheCrashingTick) {
  const WorldDef world = testing::CorridorScene(Vec2(40.8, 50.5), Vec2(-1, 0));
  Simulation sim(world, world.planners[0], 0);
  EXPECT_EQ(sim.robot().cell, (Cell{10, 50}));
  for (int tick = 0; tick < 14; ++tick) ASSERT_FALSE(sim.Step(MoveCommand{1, 0})) << tick;
  EXPECT_EQ(sim.robot().cell, (Cell{24, 50}));
  EXPECT_TRUE(sim.Step(MoveCommand{1, 0}));
  EXPECT_EQ(sim.record().outcome, Outcome::kCrashed);
  EXPECT_NEAR(sim.record().crash_time, 14.15, 1e-4);
  EXPECT_EQ(sim.record().hit, 0);
  EXPECT_EQ(sim.record().iterations, 15);
  EXPECT_EQ(sim.robot().cell, (Cell{24, 50}));  // the crashing move is not made
}

TEST(SimulationApiTest, SensingFollowsTheRobot) {
  // One still obstacle at (30.5, 50.5); the planner senses 5 units around the robot.
  WorldDef world = testing::CorridorScene(Vec2(30.5, 50.5), Vec2(0, 0));
  world.planners[0].sensing.sensing_radius = 5.0;
  Simulation sim(world, world.planners[0], 0);
  int first_seen = -1;
  while (!sim.done() && first_seen < 0) {
    if (!sim.sensed().empty()) first_seen = sim.robot().cell.x;
    else sim.Step(MoveCommand{1, 0});
  }
  // Seen once centre distance - 1.5 < 5: robot x + 0.5 > 30.5 - 6.5.
  EXPECT_EQ(first_seen, 24);
  EXPECT_TRUE(sim.grid().IsBlocked(Cell{30, 50}));
}

class Waiter : public Planner {
 public:
  PlanOutput Plan(const PlanningGrid&, const RobotState&, const std::vector<SensedObstacle>&, Cell,
                  CostLayer*) override {
    return PlanOutput{};
  }
};

TEST(SimulationApiTest, AnyPlannerRunsThroughSimulateRunAndRunBatch) {
  WorldDef world = testing::OpenArena();
  world.max_ticks = 37;
  std::atomic<int> built{0};
  const PlannerFactory factory = [&built](const PlannerDef&) {
    ++built;
    return std::make_unique<Waiter>();
  };
  const RunRecord r = SimulateRun(world, world.planners[0], 0, nullptr, factory);
  EXPECT_EQ(r.outcome, Outcome::kTimeout);
  EXPECT_EQ(r.moves, 37);
  EXPECT_EQ(r.iterations, 38);
  EXPECT_EQ(r.distance, 0.0);
  EXPECT_EQ(built.load(), 1);

  BatchOptions options;
  options.runs = 3;
  options.jobs = 2;
  options.factory = factory;
  const BatchResult batch = RunBatch(world, options);
  ASSERT_EQ(batch.records.size(), 6u);
  for (const RunRecord& record : batch.records) EXPECT_EQ(record.ticks, 37);
  EXPECT_EQ(built.load(), 7);
}

// Counts the ticks of the one run it was made for.
class TickCounter : public RunObserver {
 public:
  TickCounter(std::string planner, int run) : planner(std::move(planner)), run(run) {}
  void OnTick(const TickView& view) override {
    EXPECT_EQ(view.tick, ticks);
    ++ticks;
  }
  void OnRunEnd(const RunRecord& record) override { ended = record; }
  std::string planner;
  int run;
  int ticks = 0;
  RunRecord ended;
};

TEST(SimulationApiTest, BatchObserversComeBackInTheOrderOfTheRecords) {
  WorldDef world = testing::TableOneLike();
  world.obstacles.count = 10;
  BatchOptions options;
  options.runs = 3;
  options.jobs = 2;
  options.skip_runs = {1};
  options.observer = [](const PlannerDef& planner, int run) {
    return std::make_unique<TickCounter>(planner.name, run);
  };
  const BatchResult batch = RunBatch(world, options);
  ASSERT_EQ(batch.records.size(), 4u);  // runs 0 and 2 of A and B
  ASSERT_EQ(batch.observers.size(), batch.records.size());
  for (size_t i = 0; i < batch.records.size(); ++i) {
    const RunRecord& record = batch.records[i];
    const auto* counter = dynamic_cast<const TickCounter*>(batch.observers[i].get());
    ASSERT_NE(counter, nullptr);
    EXPECT_EQ(counter->planner, record.planner);
    EXPECT_EQ(counter->run, record.run);
    EXPECT_EQ(counter->ticks, record.ticks);
    EXPECT_EQ(counter->ended.iterations, record.iterations);
  }
  options.observer = nullptr;
  EXPECT_TRUE(RunBatch(world, options).observers.empty());
}

}  // namespace
}  // namespace dynav
