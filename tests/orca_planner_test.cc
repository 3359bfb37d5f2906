// Planner `type: orca`: its keys through the registry and the loader, its
// moves in an open arena against the rounding rule computed here, and a run
// past an obstacle coming head-on.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dynav/input_error.h"
#include "dynav/planner.h"
#include "dynav/planner_registry.h"
#include "dynav/simulation.h"
#include "dynav/world_loader.h"
#include "planner_walk.h"

namespace dynav {
namespace {

TEST(OrcaPlannerTest, ItsKeysAreReadAndChecked) {
  const PlannerRegistration* orca = FindPlannerType("orca");
  ASSERT_NE(orca, nullptr);
  EXPECT_EQ(ParamKeys(*orca), (std::vector<std::string>{"neighbor_dist", "max_neighbors", "time_horizon",
                                                         "time_horizon_obst", "preferred_speed", "toward"}));
  const WorldDef world = LoadWorldFromString(
      "planners:\n  R: {type: orca, time_horizon: 8, max_neighbors: 3, preferred_speed: 2}\n", "good.yaml");
  ASSERT_EQ(world.planners.size(), 1u);
  EXPECT_EQ(world.planners[0].type, "orca");
  try {
    LoadWorldFromString("planners:\n  R: {type: orca, time_horizon: 0}\n", "bad.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "bad.yaml:2:33: error: planners.R.time_horizon: must be > 0, got 0");
  }
  try {
    LoadWorldFromString("planners:\n  R: {type: orca, max_neighbors: 2.5}\n", "bad.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("bad.yaml:2:34: error: planners.R.max_neighbors", 0), 0u) << e.what();
  }
  try {
    LoadWorldFromString("planners:\n  R: {type: orca, time_horizon_obstacle: 2}\n", "bad.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("bad.yaml:2:19: error: ", 0), 0u) << e.what();
  }
}

// With nothing to avoid and the border far, the ORCA velocity is the
// preferred one (speed 1 towards the goal's centre, or the rest of the way),
// so each command is the move nearest it, computed here.
TEST(OrcaPlannerTest, InAnOpenArenaEachMoveIsTheMoveNearestThePreferredVelocity) {
  PlannerDef def;
  def.name = "R";
  def.type = "orca";
  const std::unique_ptr<Planner> planner = CreatePlanner(def);
  PlanningGrid grid(60, 60);
  CostLayer cost(grid.size());
  for (int speed = 1; speed <= 2; ++speed) {
    RobotState robot{Cell{10, 12}, speed, 0.5};
    const Cell goal{45, 30};
    int ticks = 0;
    for (; ticks < 100 && robot.cell != goal; ++ticks) {
      const Vec2 to_goal = CellCentre(goal) - CellCentre(robot.cell);
      const Vec2 pref = to_goal.norm() > 1 ? Vec2(to_goal.normalized()) : to_goal;
      MoveCommand want;
      double best = std::numeric_limits<double>::infinity();
      for (int dy = -speed; dy <= speed; ++dy)
        for (int dx = -speed; dx <= speed; ++dx) {
          const double d = (Vec2(dx, dy) - pref).norm();
          if (d < best - 1e-12) best = d, want = {dx, dy};
        }
      const MoveCommand got = planner->Plan(grid, robot, {}, goal, &cost).command;
      ASSERT_EQ(got.vx, want.vx) << ticks;
      ASSERT_EQ(got.vy, want.vy) << ticks;
      robot.cell = Cell{robot.cell.x + got.vx, robot.cell.y + got.vy};
    }
    EXPECT_EQ(robot.cell, goal);
  }
  const WorldDef world = LoadWorldFromString(
      "arena: {width: 30, height: 20}\nrobot: {start: [1, 1], goal: [20, 10]}\nobstacles: {count: 0}\n"
      "planners:\n  R: {type: orca}\n",
      "open.yaml");
  EXPECT_EQ(SimulateRun(world, world.planners[0], 0).outcome, Outcome::kReached);
}

// An obstacle drives at the robot along its way to the goal, half a cell
// off its line: ORCA steps aside (the velocity obstacle's leg) and arrives
// clear of it. Exactly head-on the nearest boundary point of the velocity
// obstacle is on its cutoff disk ahead, and ORCA backs away from an
// obstacle that does not reciprocate (docs/MODEL.md, "orca").
TEST(OrcaPlannerTest, AnObstacleComingAtTheRobotIsAvoided) {
  const WorldDef world = LoadWorldFromString(
      "arena: {width: 40, height: 21}\n"
      "robot: {start: [3, 10], goal: [36, 10]}\n"
      "obstacles:\n  list:\n    - {position: [30.5, 11.0], velocity: [-1, 0], radius: 1.5}\n"
      "planners:\n  R: {type: orca, safety_margin: 0}\n",
      "oncoming.yaml");
  const RunRecord r = SimulateRun(world, world.planners[0], 0);
  EXPECT_EQ(r.outcome, Outcome::kReached);
  EXPECT_GT(r.min_clearance, 0.4);
  EXPECT_LT(r.moves, 45);  // a step aside, not a retreat (33 moves without the obstacle)
}

// A wall across the way to the goal: heading straight for the goal
// (`toward: goal`, the default) both local methods stop in front of it, as
// the potential field does; along A*'s path over the static cells
// (`toward: path`) both walk around it. Social force does so without its
// wall term (U0 0): with the paper's U0 and R the wall's corner, which the
// robot's moves pass 0.21 from, pushes it back each time (docs/MODEL.md).
TEST(OrcaPlannerTest, TowardPathLeadsAroundAWallWhereTowardGoalStops) {
  const PlanningGrid grid = testing::WallAcrossTheWay();
  const Cell goal{30, 10};
  for (const char* type : {"orca", "social-force"})
    for (const char* toward : {"goal", "path"}) {
      SCOPED_TRACE(std::string(type) + ", toward " + toward);
      const bool walls_off = std::string(type) == "social-force" && std::string(toward) == "path";
      const WorldDef world = LoadWorldFromString(std::string("planners:\n  P: {type: ") + type + ", toward: " +
                                                     toward + (walls_off ? ", U0: 0" : "") + "}\n",
                                                 "toward.yaml");
      const std::unique_ptr<Planner> planner = CreatePlanner(world.planners[0]);
      planner->StartRun(RunContext{});
      const Cell end = testing::WalkOnGrid(*planner, grid, RobotState{Cell{10, 10}, 1, 0.5}, goal, 200);
      if (std::string(toward) == "goal") {
        EXPECT_NE(end, goal);
        EXPECT_LT(end.x, 20);
      } else {
        EXPECT_EQ(end, goal);
      }
    }
}

}  // namespace
}  // namespace dynav
