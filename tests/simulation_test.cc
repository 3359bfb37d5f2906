#include "dynav/simulation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "dynav/input_error.h"
#include "sim_fixtures.h"

namespace dynav {
namespace {

using testing::CorridorScene;
using testing::OpenArena;

// The paper's unobstructed rows (Tables I and III, SPEC section 4).
TEST(SimulationTest, UnobstructedRunsMatchThePaper) {
  for (const auto& [speed, moves, iterations, distance] :
       {std::tuple{1, 97, 99, 137.1787}, std::tuple{2, 48, 50, 135.7645}}) {
    const WorldDef world = OpenArena(speed);
    for (const PlannerDef& planner : world.planners) {
      const RunRecord r = SimulateRun(world, planner, 0);
      EXPECT_EQ(r.outcome, Outcome::kReached) << planner.name;
      EXPECT_EQ(r.moves, moves) << planner.name;
      EXPECT_EQ(r.iterations, iterations) << planner.name;
      EXPECT_NEAR(r.distance, distance, 5e-5) << planner.name;
      EXPECT_EQ(r.crashed, 0);
    }
  }
}

// Robot centre x(t) = 10.5 + t, obstacle x(t) = x0 - v t on the same line:
// contact (centre distance 2) at t = (x0 - 12.5) / (1 + v).
double HeadOnContactTime(double x0, double v) { return (x0 - 12.5) / (1.0 + v); }

TEST(SimulationTest, HeadOnSceneCrashesAtTheComputedTickAndSubstep) {
  const double x0 = 40.8;
  const WorldDef world = CorridorScene(Vec2(x0, 50.5), Vec2(-1, 0));
  const RunRecord r = SimulateRun(world, world.planners[0], 0);
  const double t = HeadOnContactTime(x0, 1.0);  // 14.15: tick 14, substep 0
  ASSERT_EQ(r.outcome, Outcome::kCrashed);
  EXPECT_NEAR(r.crash_time, t, 1e-4);
  EXPECT_EQ(static_cast<int>(std::floor(r.crash_time)), 14);
  EXPECT_EQ(static_cast<int>(std::floor((r.crash_time - 14) * 4)), 0);
  EXPECT_EQ(r.ticks, 15);
  EXPECT_EQ(r.moves, 14);  // the crashing move is not counted
  EXPECT_NEAR(r.distance, 14.0, 1e-12);
  EXPECT_EQ(r.iterations, 15);
}

TEST(SimulationTest, PassingAtClearanceOneHundredthDoesNotCrash) {
  // Opposite lane, centre offset 2.01 = r_r + r_o + 0.01.
  const WorldDef world = CorridorScene(Vec2(60.5, 50.5 + 2.01), Vec2(-1, 0));
  const RunRecord r = SimulateRun(world, world.planners[0], 0);
  EXPECT_EQ(r.outcome, Outcome::kReached);
  EXPECT_NEAR(r.min_clearance, 0.01, 1e-5);  // Box2D keeps positions in float
}

TEST(SimulationTest, FastHeadOnObstacleIsNeverMissed) {
  // 2 units per tick against the robot's 1: 3 units of closing per tick, so
  // end-of-step checks with one step per tick can jump over the contact.
  for (int substeps : {1, 2, 4}) {
    for (int k = 0; k < 40; ++k) {
      const double x0 = 40.0 + k * 0.037;
      const WorldDef world = CorridorScene(Vec2(x0, 50.5), Vec2(-2, 0), substeps);
      const RunRecord r = SimulateRun(world, world.planners[0], 0);
      ASSERT_EQ(r.outcome, Outcome::kCrashed) << "substeps " << substeps << " x0 " << x0;
      EXPECT_NEAR(r.crash_time, HeadOnContactTime(x0, 2.0), 1e-4);
    }
  }
}

// Records what the robot does at every tick start.
class RobotMotionChecker : public RunObserver {
 public:
  explicit RobotMotionChecker(int max_speed) : max_speed_(max_speed) {}
  void OnTick(const TickView& view) override {
    const BodySample& start = view.samples->front();
    ASSERT_TRUE(start.is_robot);
    EXPECT_EQ(start.position, CellCentre(view.robot_cell));
    const MoveCommand c = view.plan->command;
    EXPECT_LE(std::abs(c.vx), max_speed_);
    EXPECT_LE(std::abs(c.vy), max_speed_);
    EXPECT_EQ(start.velocity, Vec2(c.vx, c.vy));
    ++ticks_;
  }
  int ticks_ = 0;

 private:
  int max_speed_;
};

// Static contact is a crash like obstacle contact. The loader refuses a start
// whose disk overlaps the border, so this world is built in code: a robot of
// radius 0.8 on the border cell (0, 50) overlaps the border from t = 0.
TEST(SimulationTest, ADiskOverlappingTheBorderCrashesIntoStaticAtOnce) {
  WorldDef world = OpenArena();
  world.robot.start = Cell{0, 50};
  world.robot.goal = Cell{10, 50};
  world.robot.radius = 0.8;
  const RunRecord r = SimulateRun(world, world.planners[0], 0);
  ASSERT_EQ(r.outcome, Outcome::kCrashed);
  EXPECT_EQ(r.hit, RunRecord::kHitStatic);
  EXPECT_EQ(r.crash_time, 0.0);
  EXPECT_EQ(r.moves, 0);
  // Radius 0.5 only touches the border there: the run arrives.
  world.robot.radius = 0.5;
  const RunRecord touching = SimulateRun(world, world.planners[0], 0);
  EXPECT_EQ(touching.outcome, Outcome::kReached);
  EXPECT_EQ(touching.hit, RunRecord::kHitNone);
}

TEST(SimulationTest, ACrashNamesTheObstacleHit) {
  const WorldDef world = CorridorScene(Vec2(40.8, 50.5), Vec2(-1, 0));
  EXPECT_EQ(SimulateRun(world, world.planners[0], 0).hit, 0);
}

TEST(SimulationTest, RobotSitsOnCellCentresAndMovesByIntegerSteps) {
  for (int speed : {1, 2}) {
    WorldDef world = testing::TableOneLike();
    world.robot.max_speed = speed;
    for (int run = 0; run < 5; ++run) {
      for (const PlannerDef& planner : world.planners) {
        RobotMotionChecker checker(speed);
        const RunRecord r = SimulateRun(world, planner, run, &checker);
        EXPECT_EQ(checker.ticks_, r.ticks);
      }
    }
  }
}

TEST(SimulationTest, PlannersMeetTheSameInitialWorld) {
  const WorldDef world = testing::TableOneLike();
  const auto a = PlaceObstacles(world, 3), b = PlaceObstacles(world, 3), c = PlaceObstacles(world, 4);
  ASSERT_EQ(a.size(), 5u);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].position, b[i].position);
    EXPECT_EQ(a[i].velocity, b[i].velocity);
  }
  EXPECT_NE(a[0].position, c[0].position);
}

TEST(SimulationTest, RandomPlacementRespectsClearances) {
  WorldDef world = testing::TableOneLike();
  world.obstacles.count = 30;
  world.obstacles.speed = SpeedMode::kUniform;
  for (int run = 0; run < 50; ++run) {
    const auto obstacles = PlaceObstacles(world, run);
    ASSERT_EQ(obstacles.size(), 30u);
    for (size_t i = 0; i < obstacles.size(); ++i) {
      const ObstacleSpec& o = obstacles[i];
      EXPECT_GE(o.position.x(), o.radius);
      EXPECT_LE(o.position.x(), world.arena.width - o.radius);
      EXPECT_GE((o.position - CellCentre(world.robot.start)).norm(), 3.0 + o.radius);
      EXPECT_GE((o.position - CellCentre(world.robot.goal)).norm(), 3.0 + o.radius);
      EXPECT_GT(o.velocity.norm(), 0.0);
      EXPECT_LE(o.velocity.norm(), world.obstacles.max_speed + 1e-12);
      for (size_t j = 0; j < i; ++j)
        EXPECT_GE((o.position - obstacles[j].position).norm(), 2 * o.radius);
    }
  }
}

TEST(SimulationTest, ImpossiblePlacementIsAnInputError) {
  WorldDef world = testing::TableOneLike();
  world.obstacles.count = 2000;
  EXPECT_THROW(PlaceObstacles(world, 0), InputError);
}

}  // namespace
}  // namespace dynav
