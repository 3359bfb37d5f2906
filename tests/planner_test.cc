// Planners A and B and the move rule they share.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dynav/planner.h"
#include "plan/apf_planner.h"

namespace dynav {
namespace {

PlannerDef Def(const std::string& type) {
  PlannerDef def;
  def.name = type == "astar" ? "A" : "B";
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

// The case: the knight's move (0,0) -> (2,1) keeps its centre line
// out of the blocked (0,1) but sweeps the disk 0.276 into it; a robot of
// radius 0.5 steps back to (1,0), a point robot takes it.
TEST(FarthestReachableMoveTest, TheSweptDiskKeepsClearOfStaticCells) {
  PlanningGrid grid(5, 5);
  grid.Set(Cell{0, 1}, CellState::kStatic);
  const std::vector<Cell> path = {{0, 0}, {1, 0}, {2, 1}};
  const MoveCommand point = FarthestReachableMove(grid, path, 2, 0.0);
  EXPECT_EQ(point.vx, 2);
  EXPECT_EQ(point.vy, 1);
  const MoveCommand disk = FarthestReachableMove(grid, path, 2, 0.5);
  EXPECT_EQ(disk.vx, 1);
  EXPECT_EQ(disk.vy, 0);
  // Along the border a radius-0.5 robot only touches it; a wider one may not
  // take a step whose disk would leave the arena, even the first.
  EXPECT_EQ(FarthestReachableMove(PlanningGrid(5, 5), {{0, 0}, {1, 0}, {2, 0}}, 2, 0.5).vx, 2);
  EXPECT_EQ(FarthestReachableMove(PlanningGrid(5, 5), {{1, 1}, {0, 1}}, 2, 0.8).vx, 0);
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

// Whether B's repulsion was on in this plan: it counts the tick.
bool RepulsionOn(const PlanOutput& plan) {
  for (const CounterIncrement& c : plan.diagnostics.counters)
    if (std::string(c.name) == "repulsion_ticks") return true;
  return false;
}

// The overlay of plan labelled label; fails the test when there is none.
const Overlay& OverlayOf(const PlanOutput& plan, const std::string& label) {
  for (const Overlay& overlay : plan.diagnostics.overlays)
    if (overlay.label == label) return overlay;
  ADD_FAILURE() << "no overlay '" << label << "'";
  static const Overlay none;
  return none;
}

TEST(PlannerTest, WithoutThreatsBPlansLikeA) {
  PlanningGrid grid(40, 40);
  CostLayer cost(grid.size());
  auto a = CreatePlanner(Def("astar"));
  auto b = CreatePlanner(Def("astar-apf"));
  const RobotState robot{{5, 5}, 1, 0.5};
  // An obstacle moving away from the robot is no threat.
  const std::vector<SensedObstacle> away = {{0, Vec2(10.5, 10.5), Vec2(1, 1), 1.5}};
  const PlanOutput pa = a->Plan(grid, robot, away, Cell{30, 30}, &cost);
  const PlanOutput pb = b->Plan(grid, robot, away, Cell{30, 30}, &cost);
  EXPECT_FALSE(RepulsionOn(pb));
  EXPECT_TRUE(OverlayOf(pb, "on course").disks.empty());
  // Both searched the open grid and found the goal; B's repulsion stayed off.
  for (const PlanOutput* p : {&pa, &pb}) {
    ASSERT_TRUE(p->diagnostics.search.has_value());
    EXPECT_EQ(p->diagnostics.search->status, SearchStatus::kFound);
    EXPECT_GE(p->diagnostics.search->expanded, 1);
  }
  EXPECT_TRUE(pa.diagnostics.overlays.empty());  // A draws nothing of its own
  EXPECT_TRUE(pa.diagnostics.counters.empty());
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

TEST(PlannerTest, BShadesItsLocalScopeAndLeavesTheAwayConeCheapest) {
  PlanningGrid grid(40, 40);
  CostLayer cost(grid.size());
  auto b = CreatePlanner(Def("astar-apf"));
  const RobotState robot{{20, 20}, 1, 0.5};
  // A threat coming from the east, straight at the robot.
  const std::vector<SensedObstacle> threat = {{3, Vec2(25.5, 20.5), Vec2(-1, 0), 1.5}};
  const PlanOutput out = b->Plan(grid, robot, threat, Cell{38, 20}, &cost);
  ASSERT_TRUE(RepulsionOn(out));
  // The threat is ringed where it is, and the shaded cells are the cost layer's.
  const Overlay& course = OverlayOf(out, "on course");
  ASSERT_EQ(course.disks.size(), 1u);
  EXPECT_EQ(course.disks[0].centre, Vec2(25.5, 20.5));
  EXPECT_EQ(course.disks[0].radius, 1.5);
  EXPECT_EQ(OverlayOf(out, "repulsion").cells.size(), cost.touched().size());
  EXPECT_GE(cost.min_factor(), 1.0f);  // the heuristic stays admissible
  // Only the cells the robot can reach this tick (v_max 1: the 3 x 3 block)
  // are shaded; every one of them is within rho0 = 6 of the threat's surface.
  EXPECT_EQ(cost.touched().size(), 9u);
  for (const int index : cost.touched()) {
    const Cell c = grid.CellOf(index);
    EXPECT_LE(std::abs(c.x - 20), 1);
    EXPECT_LE(std::abs(c.y - 20), 1);
  }
  const float west = cost.Factor(grid.Index(Cell{19, 20}));   // away from the threat
  const float north = cost.Factor(grid.Index(Cell{20, 21}));  // beside it
  const float east = cost.Factor(grid.Index(Cell{21, 20}));   // towards it
  // Repulsion alone in the away cone: eta (1/rho - 1/rho0)^2, rho = 6 - 1.5.
  EXPECT_FLOAT_EQ(west, static_cast<float>(1.0 + 4.0 * std::pow(1.0 / 4.5 - 1.0 / 6.0, 2)));
  EXPECT_GT(north, 1.0f / 0.5f);  // the surroundings factor, plus repulsion
  EXPECT_GT(east, north);         // nearer the threat
  EXPECT_EQ(cost.Factor(grid.Index(Cell{18, 20})), 1.0f);  // out of reach this tick
}

TEST(PlannerTest, BTakesASideStepWhenTheDetourCostsLessThanTheShading) {
  // The paper worlds' B (docs/CALIBRATION.md) and a threat coming down the
  // diagonal the robot wants to take to its goal.
  PlannerDef def = Def("astar-apf");
  ApfParams& b_params = def.MutableParams<ApfParams>();
  b_params.influence_radius = 16.0;
  b_params.repulsion_gain = 1.0;
  b_params.repulsion_radius = 8.0;
  b_params.opposite_discount = 0.35;
  b_params.search = ApfSearch::kGrid;  // the whole path on the shaded layer
  PlanningGrid grid(40, 40);
  CostLayer cost(grid.size());
  const RobotState robot{{20, 20}, 1, 0.5};
  const std::vector<SensedObstacle> threat = {{0, Vec2(26.5, 26.5), Vec2(-1, -1), 1.5}};
  auto a = CreatePlanner(Def("astar"));
  const PlanOutput along = a->Plan(grid, robot, threat, Cell{38, 38}, &cost);
  EXPECT_EQ(along.command.vx, 1);
  EXPECT_EQ(along.command.vy, 1);
  // Straight on costs sqrt(2) (2.86 + repulsion) for the first move; a step
  // north or east costs 1 (2.86 + less repulsion) and 1 more later on.
  auto b = CreatePlanner(def);
  const PlanOutput aside = b->Plan(grid, robot, threat, Cell{38, 38}, &cost);
  EXPECT_TRUE(RepulsionOn(aside));
  EXPECT_EQ(std::abs(aside.command.vx) + std::abs(aside.command.vy), 1)
      << aside.command.vx << "," << aside.command.vy;
  // The paper worlds' reading, eq. (4) over the reachable cells: the cheapest
  // f = g + h is a step into the away cone (south or west on its edge: g 1,
  // h about 26.2; south-west: g 1.41, h 26.9), not aside (g 2.86 and more).
  b_params.search = ApfSearch::kLocal;
  const PlanOutput back = CreatePlanner(def)->Plan(grid, robot, threat, Cell{38, 38}, &cost);
  EXPECT_EQ(back.command.vx + back.command.vy, -1) << back.command.vx << "," << back.command.vy;
  EXPECT_LE(back.command.vx, 0);
  EXPECT_LE(back.command.vy, 0);
}

TEST(PlannerTest, BsLocalScopeGrowsWithItsSpeed) {
  PlanningGrid grid(40, 40);
  CostLayer cost(grid.size());
  auto b = CreatePlanner(Def("astar-apf"));
  const RobotState fast{{20, 20}, 2, 0.5};
  const std::vector<SensedObstacle> threat = {{0, Vec2(25.5, 20.5), Vec2(-1, 0), 1.5}};
  b->Plan(grid, fast, threat, Cell{38, 20}, &cost);
  EXPECT_EQ(cost.touched().size(), 25u);  // 5 x 5, all near the threat or off its cone
  EXPECT_NE(cost.Factor(grid.Index(Cell{22, 22})), 1.0f);
  EXPECT_EQ(cost.Factor(grid.Index(Cell{23, 20})), 1.0f);
  // At the grid's corner the scope is clipped.
  const RobotState corner{{0, 0}, 2, 0.5};
  const std::vector<SensedObstacle> near_corner = {{0, Vec2(4.5, 0.5), Vec2(-1, 0), 1.5}};
  b->Plan(grid, corner, near_corner, Cell{38, 38}, &cost);
  EXPECT_EQ(cost.touched().size(), 9u);
}

TEST(PlannerTest, BsReadingsOfTheOppositeCells) {
  // A threat from the east; the robot wants to go east.
  PlanningGrid grid(40, 40);
  CostLayer cost(grid.size());
  const RobotState robot{{20, 20}, 1, 0.5};
  const std::vector<SensedObstacle> threat = {{0, Vec2(30.5, 20.5), Vec2(-1, 0), 1.5}};
  PlannerDef def = Def("astar-apf");
  ApfParams& b_params = def.MutableParams<ApfParams>();
  b_params.repulsion_gain = 0.0;
  b_params.opposite_discount = 0.5;
  b_params.influence_radius = 16.0;
  // lower: the away cells (west) cost 0.5, the rest stays at 1.
  b_params.opposite_cost = ApfOppositeCost::kLower;
  CreatePlanner(def)->Plan(grid, robot, threat, Cell{38, 20}, &cost);
  EXPECT_FLOAT_EQ(cost.Factor(grid.Index(Cell{19, 20})), 0.5f);
  EXPECT_FLOAT_EQ(cost.Factor(grid.Index(Cell{21, 20})), 1.0f);
  EXPECT_FLOAT_EQ(cost.min_factor(), 0.5f);
  // opposite_of: path, with the threat coming from the north instead: the
  // cheap cells are those against the path (west), not those away from the
  // threat (south).
  const std::vector<SensedObstacle> from_north = {{0, Vec2(20.5, 28.5), Vec2(0, -1), 1.5}};
  b_params.opposite_of = ApfOppositeOf::kPath;
  CreatePlanner(def)->Plan(grid, robot, from_north, Cell{38, 20}, &cost);
  EXPECT_FLOAT_EQ(cost.Factor(grid.Index(Cell{19, 20})), 0.5f);
  EXPECT_FLOAT_EQ(cost.Factor(grid.Index(Cell{20, 19})), 1.0f);
  // shade: disk reaches beyond the local scope, to influence_radius.
  b_params.opposite_of = ApfOppositeOf::kThreat;
  b_params.opposite_cost = ApfOppositeCost::kRaise;
  b_params.shade = ApfShade::kDisk;
  CreatePlanner(def)->Plan(grid, robot, threat, Cell{38, 20}, &cost);
  EXPECT_FLOAT_EQ(cost.Factor(grid.Index(Cell{30, 20})), 2.0f);  // 10 cells east, outside the away cone
  EXPECT_FLOAT_EQ(cost.Factor(grid.Index(Cell{10, 20})), 1.0f);  // 10 cells west, inside it
  EXPECT_FLOAT_EQ(cost.Factor(grid.Index(Cell{20, 37})), 1.0f);  // 17 cells north: beyond the disk
}

TEST(PlannerTest, BsLocalSearchAndForceReadingsStepAwayFromTheThreat) {
  PlanningGrid grid(40, 40);
  CostLayer cost(grid.size());
  const RobotState robot{{20, 20}, 1, 0.5};
  // Straight at the robot from the east, and the goal beyond the threat.
  const std::vector<SensedObstacle> threat = {{0, Vec2(24.5, 20.5), Vec2(-1, 0), 1.5}};
  PlannerDef def = Def("astar-apf");
  ApfParams& b_params = def.MutableParams<ApfParams>();
  b_params.influence_radius = 16.0;
  b_params.repulsion_radius = 8.0;
  // Force: the push (gain 4, rho = 2.5: 4 (1/2.5 - 1/8) = 1.1) beats the
  // goal's unit pull, so the robot steps west.
  b_params.repulsion = ApfRepulsion::kForce;
  const PlanOutput fled = CreatePlanner(def)->Plan(grid, robot, threat, Cell{38, 20}, &cost);
  EXPECT_TRUE(RepulsionOn(fled));
  EXPECT_EQ(fled.command.vx, -1);
  EXPECT_EQ(fled.command.vy, 0);
  // Without a threat B is A, whatever its reading.
  const PlanOutput free = CreatePlanner(def)->Plan(grid, robot, {}, Cell{38, 20}, &cost);
  EXPECT_FALSE(RepulsionOn(free));
  EXPECT_EQ(free.command.vx, 1);
  // Local search (eq. 4) on the cost layer: every cell but the away cone's
  // costs 1 / 0.2 = 5 per unit, so the cheapest f = g + h is a step west
  // (g 1, h + 1) rather than east (g 5, h - 1).
  b_params.repulsion = ApfRepulsion::kCost;
  b_params.search = ApfSearch::kLocal;
  b_params.repulsion_gain = 0.0;
  b_params.opposite_discount = 0.2;
  const PlanOutput local = CreatePlanner(def)->Plan(grid, robot, threat, Cell{38, 20}, &cost);
  EXPECT_EQ(local.command.vx, -1);
  EXPECT_EQ(local.command.vy, 0);
  // With no shading cost at all it heads for the goal, the farthest cell of
  // the straight line at speed 2.
  b_params.opposite_discount = 1.0;
  const RobotState fast{{20, 20}, 2, 0.5};
  const PlanOutput straight = CreatePlanner(def)->Plan(grid, fast, threat, Cell{38, 20}, &cost);
  EXPECT_EQ(straight.command.vx, 2);
  EXPECT_EQ(straight.command.vy, 0);
  // Fleeing at speed 2: with local_moves: eight (sec. III.B's 8-node motion
  // at full speed) the step west is 2 cells; with all, a 1-cell step is
  // cheaper (f = g + h grows by about 2 per cell moved away).
  b_params.opposite_discount = 0.2;
  b_params.local_moves = ApfMoves::kEight;
  const PlanOutput full = CreatePlanner(def)->Plan(grid, fast, threat, Cell{38, 20}, &cost);
  EXPECT_EQ(full.command.vx, -2);
  EXPECT_EQ(full.command.vy, 0);
  b_params.local_moves = ApfMoves::kAll;
  const PlanOutput shortest = CreatePlanner(def)->Plan(grid, fast, threat, Cell{38, 20}, &cost);
  EXPECT_EQ(std::max(std::abs(shortest.command.vx), std::abs(shortest.command.vy)), 1)
      << shortest.command.vx << "," << shortest.command.vy;
}

}  // namespace
}  // namespace dynav
