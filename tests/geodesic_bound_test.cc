// GeodesicBound (src/plan/geodesic_bound.cc), the state lattice's bound
// around the static cells: exact where the shortest path is worked by hand,
// never above a real path on random maps, and O's A* through a wall
// (docs/MODEL.md, "Continuous robots: the state lattice").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <queue>
#include <random>

#include "plan/geodesic_bound.h"
#include "plan/state_lattice.h"

namespace dynav {
namespace {

constexpr double kHalfDiagonal = 0.7071067811865476;

// A 20 x 20 arena with a wall x = 10 from the floor up to y = 15.
ArenaDef WallArena() {
  ArenaDef arena;
  arena.width = arena.height = 20;
  arena.blocked.assign(400, 0);
  for (int y = 0; y < 15; ++y) arena.blocked[y * 20 + 10] = 1;
  return arena;
}

TEST(GeodesicBoundTest, ShortestPathAroundAWallWorkedByHand) {
  const Vec2 goal(15.5, 2.5), from(5.5, 2.5);
  const double rho = 1.0;
  GeodesicBound bound(WallArena(), goal, rho);
  // Over the wall's top: to its corner (10, 15), along its top to (11, 15),
  // down to the goal.
  const double path = (Vec2(10, 15) - from).norm() + 1.0 + (goal - Vec2(11, 15)).norm();
  EXPECT_NEAR(bound.LowerBound(from), path - kHalfDiagonal - rho, 1e-5);
  // Anywhere in the cell the same (one value a cell), far above the straight line.
  EXPECT_EQ(bound.LowerBound(Vec2(5.01, 2.99)), bound.LowerBound(from));
  EXPECT_GT(bound.LowerBound(from), (goal - from).norm() + 10.0);
  // Where the goal is in sight the straight line less the slack.
  EXPECT_NEAR(bound.LowerBound(Vec2(14.5, 10.5)), (goal - Vec2(14.5, 10.5)).norm() - kHalfDiagonal - rho, 1e-5);
  // No static cells: nothing known.
  ArenaDef open;
  open.width = open.height = 20;
  EXPECT_EQ(GeodesicBound(open, goal, rho).LowerBound(from), 0.0);
}

// Shortest paths of a disk of radius r on a lattice of spacing 0.05 with 16
// neighbours, over the points at least r from every blocked square: each is
// a real path (an edge is shorter than r, so it stays off the squares), so
// no lower bound may exceed it.
std::vector<double> FineDistances(const ArenaDef& arena, const Vec2& goal, double r, double step) {
  const int nx = static_cast<int>(arena.width / step) + 1, ny = static_cast<int>(arena.height / step) + 1;
  const auto point = [&](int i) { return Vec2((i % nx) * step, (i / nx) * step); };
  std::vector<char> ok(static_cast<size_t>(nx) * ny);
  for (int i = 0; i < nx * ny; ++i) ok[i] = !arena.DiskOverlapsBlocked(point(i), r);
  std::vector<double> dist(ok.size(), INFINITY);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  const int g = static_cast<int>(std::lround(goal.y() / step)) * nx + static_cast<int>(std::lround(goal.x() / step));
  dist[g] = 0.0;
  open.push({0.0, g});
  const int moves[16][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1},
                            {2, 1}, {2, -1}, {-2, 1}, {-2, -1}, {1, 2}, {1, -2}, {-1, 2}, {-1, -2}};
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist[i]) continue;
    for (const auto& m : moves) {
      const int x = i % nx + m[0], y = i / nx + m[1];
      if (x < 0 || y < 0 || x >= nx || y >= ny || !ok[y * nx + x]) continue;
      const double nd = d + step * std::hypot(m[0], m[1]);
      if (nd < dist[y * nx + x]) dist[y * nx + x] = nd, open.push({nd, y * nx + x});
    }
  }
  return dist;
}

TEST(GeodesicBoundTest, NeverAboveARealPathOnRandomMaps) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> cell(0, 11);
  const double step = 0.05, r = 0.3;
  int compared = 0, above_straight = 0;
  for (int k = 0; k < 12; ++k) {
    ArenaDef arena;
    arena.width = arena.height = 12;
    arena.blocked.assign(144, 0);
    for (int b = 0; b < 30; ++b) arena.blocked[cell(rng) * 12 + cell(rng)] = 1;
    Cell goal_cell{cell(rng), cell(rng)};
    arena.blocked[goal_cell.y * 12 + goal_cell.x] = 0;
    const Vec2 goal = CellCentre(goal_cell);
    GeodesicBound bound(arena, goal, 0.0);
    const std::vector<double> fine = FineDistances(arena, goal, r, step);
    const int nx = static_cast<int>(12 / step) + 1;
    for (size_t i = 0; i < fine.size(); i += 7) {
      if (!std::isfinite(fine[i])) continue;
      const Vec2 p((i % nx) * step, (i / nx) * step);
      const double lower = bound.LowerBound(p);
      ASSERT_LE(lower, fine[i] + 1e-9) << "map " << k << " at " << p.transpose();
      ++compared;
      above_straight += lower > (p - goal).norm() - kHalfDiagonal + 0.5;
    }
  }
  // The maps' walls matter: the bound beats the straight line in many places.
  EXPECT_GT(compared, 10000);
  EXPECT_GT(above_straight, compared / 20);
}

// O's exact A* behind a wall, no moving obstacles: it completes within
// 100,000 expansions (24,691 on 2026-12-18; with the straight line alone,
// a temporary patch, 552,165: the wall's near side looks over 20 ticks nearer the
// goal than it is, and A* floods it), the earliest arrival's
// plan never has more ticks left than the bound says at any of its poses,
// and the bound at the start is far above the straight line's.
TEST(GeodesicBoundTest, OracleSearchThroughAWallKeepsTheBound) {
  WorldDef world;
  world.arena = WallArena();
  world.robot.kinematics.model = RobotModel::kHolonomic;
  world.robot.kinematics.max_speed = 1.0;
  world.robot.kinematics.max_accel = 0.5;
  world.robot.radius = 0.5;
  world.robot.start = Cell{5, 2};
  world.robot.goal = Cell{15, 2};
  world.robot.goal_tolerance = 0.5;
  StateLattice lattice(world, LatticeOptions{});
  ObstacleFuture future;
  future.substeps = 4;
  for (int b = 0; b <= 80 * future.substeps; ++b) future.AddBoundary({});
  LatticeQuery query;
  query.start.position = CellCentre(world.robot.start);
  query.horizon = 80;
  query.max_expansions = 100000;
  const LatticePlan plan = lattice.Search(future, query);
  std::printf("through the wall: %d ticks, %d expansions\n", plan.ticks, plan.expanded);
  ASSERT_TRUE(plan.reached);
  ASSERT_TRUE(plan.complete);
  GeodesicBound bound(world.arena, CellCentre(world.robot.goal), kHalfDiagonal);
  for (int k = 0; k <= plan.ticks; ++k) EXPECT_LE(bound.LowerBound(plan.poses[k].position), plan.ticks - k) << k;
  EXPECT_GT(bound.LowerBound(query.start.position), 20.0);
  EXPECT_GE(plan.ticks, 25);
}

}  // namespace
}  // namespace dynav
