// Planners A and B and the move rule they share.
#include <gtest/gtest.h>

#include <random>

#include "dynav/planner.h"
#include "plan/apf_planner.h"

namespace dynav {
namespace {

PlannerDef Def(PlannerType type) {
  PlannerDef def;
  def.name = type == PlannerType::kAstar ? "A" : "B";
  def.type = type;
  return def;
}

TEST(FarthestReachableMoveTest, TakesTheFarthestPathCellWithinReach) {
  PlanningGrid grid(20, 20);
  const std::vector<Cell> path = {{2, 2}, {3, 3}, {4, 4}, {5, 5}, {6, 5}};
  EXPECT_EQ(FarthestReachableMove(grid, path, 1).vx, 1);
  const MoveCommand two = FarthestReachableMove(grid, path, 2);
  EXPECT_EQ(two.vx, 2);
  EXPECT_EQ(two.vy, 2);
  const MoveCommand four = FarthestReachableMove(grid, path, 4);  // (6,5) is within reach too
  EXPECT_EQ(four.vx, 4);
  EXPECT_EQ(four.vy, 3);
  EXPECT_EQ(FarthestReachableMove(grid, {{2, 2}}, 2).vx, 0);  // at the end: wait
}

TEST(FarthestReachableMoveTest, NeverCrossesABlockedCellOrCorner) {
  // Path around a blocked (1,0): the shortcut (0,0) -> (1,1) would cut its corner.
  PlanningGrid grid(5, 5);
  grid.Set(Cell{1, 0}, CellState::kObstacle);
  const MoveCommand m = FarthestReachableMove(grid, {{0, 0}, {0, 1}, {1, 1}}, 1);
  EXPECT_EQ(m.vx, 0);
  EXPECT_EQ(m.vy, 1);
  // A straight two-cell move through a blocked cell is cut back.
  PlanningGrid wall(6, 6);
  wall.Set(Cell{2, 1}, CellState::kStatic);
  // (3,1): the segment passes (2,1); (2,2): the diagonal cuts (2,1)'s corner.
  const MoveCommand s = FarthestReachableMove(wall, {{1, 1}, {1, 2}, {2, 2}, {3, 1}}, 2);
  EXPECT_EQ(s.vx, 0);
  EXPECT_EQ(s.vy, 1);
}

TEST(FarthestReachableMoveTest, RandomPathsGiveLegalMoves) {
  std::mt19937 rng(3);
  AstarSearch search;
  for (int trial = 0; trial < 300; ++trial) {
    PlanningGrid grid(30, 30);
    for (int i = 0; i < grid.size(); ++i)
      if (rng() % 4 == 0) grid.Set(i, CellState::kObstacle);
    const Cell start{static_cast<int>(rng() % 30), static_cast<int>(rng() % 30)};
    const Cell goal{static_cast<int>(rng() % 30), static_cast<int>(rng() % 30)};
    grid.Set(goal, CellState::kFree);
    const PathResult path = search.Find(grid, start, goal);
    const int v_max = 1 + static_cast<int>(rng() % 3);
    const MoveCommand m = FarthestReachableMove(grid, path.cells, v_max);
    EXPECT_LE(std::abs(m.vx), v_max);
    EXPECT_LE(std::abs(m.vy), v_max);
    const Cell to{start.x + m.vx, start.y + m.vy};
    ASSERT_TRUE(grid.Contains(to));
    if (to != start) EXPECT_FALSE(grid.IsBlocked(to));
    if (path.cells.size() >= 2) EXPECT_NE(to, start);  // a path always gives progress
  }
}

TEST(PlannerTest, WithoutThreatsBPlansLikeA) {
  PlanningGrid grid(40, 40);
  CostLayer cost(grid.size());
  auto a = CreatePlanner(Def(PlannerType::kAstar));
  auto b = CreatePlanner(Def(PlannerType::kAstarApf));
  const RobotState robot{{5, 5}, 1, 0.5};
  // An obstacle moving away from the robot is no threat.
  const std::vector<SensedObstacle> away = {{0, Vec2(10.5, 10.5), Vec2(1, 1), 1.5}};
  const PlanOutput pa = a->Plan(grid, robot, away, Cell{30, 30}, &cost);
  const PlanOutput pb = b->Plan(grid, robot, away, Cell{30, 30}, &cost);
  EXPECT_FALSE(pb.repulsion_active);
  EXPECT_TRUE(cost.empty());
  EXPECT_EQ(pa.path.size(), pb.path.size());
  EXPECT_EQ(pa.command.vx, pb.command.vx);
  EXPECT_EQ(pa.command.vy, pb.command.vy);
}

TEST(PlannerTest, CollisionCourseIsTheDotProductTestWithinTheInfluenceRadius) {
  const Vec2 robot(10, 10);
  EXPECT_TRUE(OnCollisionCourse({0, Vec2(14, 10), Vec2(-1, 0), 1.5}, robot, 8.0));
  EXPECT_TRUE(OnCollisionCourse({0, Vec2(14, 10), Vec2(-1, 3), 1.5}, robot, 8.0));   // d.v = 4 > 0
  EXPECT_FALSE(OnCollisionCourse({0, Vec2(14, 10), Vec2(0, 1), 1.5}, robot, 8.0));   // d.v = 0
  EXPECT_FALSE(OnCollisionCourse({0, Vec2(14, 10), Vec2(1, 0), 1.5}, robot, 8.0));   // moving away
  EXPECT_FALSE(OnCollisionCourse({0, Vec2(19, 10), Vec2(-1, 0), 1.5}, robot, 8.0));  // too far
}

TEST(PlannerTest, BShadesTheSurroundingsAndLeavesTheAwayConeCheapest) {
  PlanningGrid grid(40, 40);
  CostLayer cost(grid.size());
  auto b = CreatePlanner(Def(PlannerType::kAstarApf));
  const RobotState robot{{20, 20}, 1, 0.5};
  // A threat coming from the east, straight at the robot.
  const std::vector<SensedObstacle> threat = {{3, Vec2(25.5, 20.5), Vec2(-1, 0), 1.5}};
  const PlanOutput out = b->Plan(grid, robot, threat, Cell{38, 20}, &cost);
  EXPECT_TRUE(out.repulsion_active);
  ASSERT_EQ(out.collision_course_ids, std::vector<int>{3});
  EXPECT_FALSE(cost.empty());
  EXPECT_GE(cost.min_factor(), 1.0f);  // the heuristic stays admissible
  const float west = cost.Factor(grid.Index(Cell{16, 20}));   // away from the threat
  const float north = cost.Factor(grid.Index(Cell{20, 24}));  // beside it
  const float east = cost.Factor(grid.Index(Cell{23, 22}));   // near the threat
  EXPECT_EQ(west, 1.0f);
  EXPECT_GT(north, west);
  EXPECT_GT(east, north);  // repulsion on top
  // A heads straight at the threat towards the goal; B veers off its line.
  auto a = CreatePlanner(Def(PlannerType::kAstar));
  CostLayer unused(grid.size());
  const PlanOutput straight = a->Plan(grid, robot, threat, Cell{38, 20}, &unused);
  EXPECT_EQ(straight.command.vy, 0);
  EXPECT_NE(out.command.vy, 0) << out.command.vx << "," << out.command.vy;
}

}  // namespace
}  // namespace dynav
