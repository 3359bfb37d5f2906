// The stepping API: a Simulation driven by hand is the run SimulateRun plays,
// and both SimulateRun and RunBatch play any planner a factory builds.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include "dynav/batch.h"
#include "dynav/simulation.h"
#include "report/summary.h"
#include "sim_fixtures.h"
#include "plan/apf_planner.h"

namespace dynav {
namespace {

TEST(SimulationApiTest, SteppingByHandIsSimulateRun) {
  WorldDef world = testing::TableOneLike();
  world.obstacles.count = 20;
  for (const PlannerDef& def : world.planners) {
    for (int run = 0; run < 6; ++run) {
      const RunRecord expected = SimulateRun(world, def, run);
      Simulation sim(world, def, run);
      std::unique_ptr<Planner> planner = CreatePlanner(def);
      CostLayer cost(sim.grid().size());
      long long repulsion = 0;
      int steps = 0;
      while (!sim.done()) {
        EXPECT_EQ(sim.tick(), steps);
        const PlanOutput plan = planner->Plan(sim.grid(), sim.robot(), sim.sensed(), sim.goal(), &cost);
        for (const CounterIncrement& c : plan.diagnostics.counters) repulsion += c.by;
        const bool done = sim.Step(plan.command);
        ++steps;
        EXPECT_EQ(done, sim.done());
      }
      // The planner's own column, which SimulateRun counts from its plans.
      RunRecord record = sim.record();
      if (def.type == "astar-apf") record.counters = {{"repulsion_ticks", repulsion}};
      EXPECT_EQ(sim.tick(), expected.ticks);
      testing::ExpectSameRun(record, expected);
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

// Runs 0..2 of world's planners, each built by factory, on two threads.
BatchResult RunThreeOnTwoThreads(const WorldDef& world, const PlannerFactory& factory) {
  BatchOptions options;
  options.runs = 3;
  options.jobs = 2;
  options.factory = factory;
  return RunBatch(world, options);
}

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

  const BatchResult batch = RunThreeOnTwoThreads(world, factory);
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

// Drives (1, 0) for `honest` ticks, then commands (5, 0), over max_speed 1.
class OverLimit : public Planner {
 public:
  explicit OverLimit(int honest) : honest_(honest) {}
  PlanOutput Plan(const PlanningGrid&, const RobotState&, const std::vector<SensedObstacle>&, Cell,
                  CostLayer*) override {
    PlanOutput out;
    out.command = ticks_++ < honest_ ? MoveCommand{1, 0} : MoveCommand{5, 0};
    return out;
  }

 private:
  int honest_;
  int ticks_ = 0;
};

// Keeps the last tick's samples.
class LastTick : public RunObserver {
 public:
  void OnTick(const TickView& view) override { samples = *view.samples; }
  std::vector<BodySample> samples;
};

// Release drops asserts: the simulator itself refuses the command.
TEST(SimulationApiTest, ACommandOverMaxSpeedEndsTheRunInvalid) {
  WorldDef world = testing::TableOneLike();  // max_speed 1
  ASSERT_EQ(world.robot.max_speed, 1);
  const PlannerFactory factory = [](const PlannerDef&) { return std::make_unique<OverLimit>(4); };
  LastTick last;
  const RunRecord r = SimulateRun(world, world.planners[0], 0, &last, factory);
  EXPECT_EQ(r.outcome, Outcome::kInvalid);
  EXPECT_EQ(r.crashed, 0);
  EXPECT_EQ(r.moves, 4);  // the invalid tick moves nothing, as a crashing one
  EXPECT_EQ(r.distance, 4.0);
  EXPECT_EQ(r.ticks, 5);
  EXPECT_EQ(r.iterations, 5);
  EXPECT_EQ(r.crash_time, -1.0);
  EXPECT_EQ(r.hit, RunRecord::kHitNone);
  EXPECT_EQ(r.spl, 0.0);
  EXPECT_EQ(r.message,
            "planner 'A' at run 0, tick 4 commanded (5, 0), outside the robot's max_speed 1; the run ends invalid");
  // The invalid tick's samples: its start, the robot standing where it was.
  ASSERT_FALSE(last.samples.empty());
  EXPECT_TRUE(last.samples[0].is_robot);
  EXPECT_EQ(last.samples[0].position, CellCentre(Cell{world.robot.start.x + 4, world.robot.start.y}));
  EXPECT_EQ(last.samples[0].velocity, Vec2::Zero());
  for (const BodySample& b : last.samples) EXPECT_EQ(b.substep, 0);

  // By hand: the robot stays, and Step reports the end.
  Simulation sim(world, world.planners[1], 2);
  ASSERT_FALSE(sim.Step(MoveCommand{1, 0}));
  const Cell cell = sim.robot().cell;
  EXPECT_TRUE(sim.Step(MoveCommand{0, -2}));
  EXPECT_EQ(sim.robot().cell, cell);
  EXPECT_EQ(sim.tick(), 2);
  EXPECT_EQ(sim.record().outcome, Outcome::kInvalid);
  EXPECT_EQ(sim.record().moves, 1);
  EXPECT_EQ(sim.record().message,
            "planner 'B' at run 2, tick 1 commanded (0, -2), outside the robot's max_speed 1; the run ends invalid");

  // A batch: every run invalid, counted as failures and not as crashes.
  const BatchResult batch = RunThreeOnTwoThreads(world, factory);
  ASSERT_EQ(batch.records.size(), 6u);
  for (const RunRecord& record : batch.records) EXPECT_EQ(record.outcome, Outcome::kInvalid);
  for (const PlannerSummary& p : Summarize(world, batch.records).planners) {
    EXPECT_EQ(p.invalid, 3);
    EXPECT_EQ(p.crashed, 0);
    EXPECT_EQ(p.failure_rate, 1.0);
  }
}

// Within the limits is not invalid: max_speed 2 takes (2, -2).
TEST(SimulationApiTest, ACommandAtMaxSpeedIsPlayed) {
  WorldDef world = testing::OpenArena(2);
  world.robot.start = Cell{10, 10};
  Simulation sim(world, world.planners[0], 0);
  sim.Step(MoveCommand{2, -2});
  EXPECT_EQ(sim.robot().cell, (Cell{12, 8}));
  EXPECT_EQ(sim.record().message, "");
  EXPECT_FALSE(sim.Step(MoveCommand{-2, 2}));
  EXPECT_TRUE(sim.Step(MoveCommand{-3, 0}));
  EXPECT_EQ(sim.record().outcome, Outcome::kInvalid);
}

}  // namespace
}  // namespace dynav
