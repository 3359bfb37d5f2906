// Planner `type: apf`, the potential field alone: its keys through the
// registry, its moves against Khatib's force computed here from the formula
// and a brute force over the move set, the closed-form run of an open arena,
// and the local minimum that A* escapes and the field does not.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "dynav/input_error.h"
#include "dynav/planner.h"
#include "dynav/planner_registry.h"
#include "dynav/simulation.h"
#include "dynav/world_loader.h"
#include "planner_walk.h"

namespace dynav {
namespace {

const char* kOpen =
    "arena: {width: 30, height: 20}\n"
    "robot: {start: [1, 1], goal: [20, 10]}\n"
    "obstacles: {count: 0}\n"
    "planners:\n"
    "  F: {type: apf}\n";

TEST(PotentialFieldPlannerTest, ItsKeysAreReadAndChecked) {
  const PlannerRegistration* apf = FindPlannerType("apf");
  ASSERT_NE(apf, nullptr);
  EXPECT_EQ(ParamKeys(*apf), (std::vector<std::string>{"attraction_gain", "repulsion_gain", "repulsion_radius",
                                                        "static_repulsion_radius"}));
  try {
    LoadWorldFromString("planners:\n  F: {type: apf, repulsion_radius: 0}\n", "bad.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "bad.yaml:2:36: error: planners.F.repulsion_radius: must be > 0, got 0");
  }
}

// No obstacle and the border far: the pull alone, so the robot moves
// diagonally while it is off the goal's row, then straight: max(dx, dy)
// moves, min(dx, dy) of them diagonal.
TEST(PotentialFieldPlannerTest, AnOpenArenaTakesTheChebyshevRun) {
  const WorldDef world = LoadWorldFromString(kOpen, "open.yaml");
  const RunRecord r = SimulateRun(world, world.planners[0], 0);
  EXPECT_EQ(r.outcome, Outcome::kReached);
  EXPECT_EQ(r.moves, 19);
  EXPECT_NEAR(r.distance, 9 * std::sqrt(2.0) + 10, 1e-9);
}

// Khatib's force from its formula, with this test's own arithmetic, for a
// robot among obstacles far from static cells and the border.
Vec2 KhatibForce(const Vec2& q, const Vec2& goal, const std::vector<SensedObstacle>& obstacles, double robot_radius) {
  const double zeta = 1.0, eta = 8.0, rho0 = 6.0;  // the type's defaults
  Vec2 f = zeta * (goal - q) / (goal - q).norm();
  for (const SensedObstacle& o : obstacles) {
    const double centre_distance = (q - o.position).norm();
    const double rho = centre_distance - o.radius - robot_radius;
    if (rho < rho0) f += eta * (1 / rho - 1 / rho0) / (rho * rho) * (q - o.position) / centre_distance;
  }
  return f;
}

TEST(PotentialFieldPlannerTest, EachMoveIsTheBestProgressAlongKhatibsForce) {
  PlannerDef def;
  def.name = "F";
  def.type = "apf";
  const std::unique_ptr<Planner> planner = CreatePlanner(def);
  PlanningGrid grid(60, 60);
  CostLayer cost(grid.size());
  std::mt19937 random(7);
  std::uniform_real_distribution<double> offset(-6.0, 6.0);
  int turned = 0;
  for (int trial = 0; trial < 300; ++trial) {
    RobotState robot{Cell{30, 30}, 1 + trial % 3, 0.5};
    const Vec2 q = CellCentre(robot.cell);
    const Cell goal{50, 30 + trial % 7};
    std::vector<SensedObstacle> obstacles = {{0, q + Vec2(offset(random), offset(random)), Vec2::Zero(), 1.5}};
    if ((obstacles[0].position - q).norm() < 2.2) continue;  // overlapping the robot: not a case
    const Vec2 f = KhatibForce(q, CellCentre(goal), obstacles, robot.radius);
    // Brute force: the move of greatest d . f / |f|, then nearest the line.
    double best = 1e-12, best_offset = 1e9;
    MoveCommand want;
    for (int dy = -robot.max_speed; dy <= robot.max_speed; ++dy)
      for (int dx = -robot.max_speed; dx <= robot.max_speed; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const double p = (dx * f.x() + dy * f.y()) / f.norm();
        const double o = std::abs(dx * f.y() - dy * f.x()) / f.norm();
        if (p > best + 1e-12 || (p > best - 1e-12 && o < best_offset - 1e-12)) best = p, best_offset = o, want = {dx, dy};
      }
    const PlanOutput out = planner->Plan(grid, robot, obstacles, goal, &cost);
    EXPECT_EQ(out.command.vx, want.vx) << "trial " << trial;
    EXPECT_EQ(out.command.vy, want.vy) << "trial " << trial;
    turned += want.vx != robot.max_speed;
  }
  EXPECT_GT(turned, 20);  // the obstacles did bend the robot's course
}

// A wall across the way to the goal: the field's minimum in front of it
// holds the robot, which A* walks around.
TEST(PotentialFieldPlannerTest, AWallAcrossTheWayIsALocalMinimumAStarEscapes) {
  const PlanningGrid grid = testing::WallAcrossTheWay();
  const Cell goal{30, 10};
  for (const char* type : {"apf", "astar"}) {
    SCOPED_TRACE(type);
    PlannerDef def;
    def.name = "P";
    def.type = type;
    const std::unique_ptr<Planner> planner = CreatePlanner(def);
    const Cell end = testing::WalkOnGrid(*planner, grid, RobotState{Cell{10, 10}, 1, 0.5}, goal, 200);
    if (std::string(type) == "apf") {
      EXPECT_NE(end, goal);
      EXPECT_LT(end.x, 20);  // never past the wall
    } else {
      EXPECT_EQ(end, goal);
    }
  }
}

}  // namespace
}  // namespace dynav
