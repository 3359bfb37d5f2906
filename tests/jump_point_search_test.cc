// Jump point search, reached through AstarSearch::Find without a cost layer,
// against the brute-force oracle and against plain A* on the same queries.
#include "plan/jump_point_search.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "dynav/astar.h"
#include "dynav/cost_layer.h"
#include "grid_oracle.h"
#include "test_grids.h"

namespace dynav {
namespace {

using testing::ExpectValidPath;
using testing::OracleDistances;
using testing::RandomCell;
using testing::RandomGrid;
using testing::RandomSizedGrid;
using testing::TestGrid;

constexpr double kTolerance = 1e-9;

SearchOptions Options(Heuristic h, bool partial, bool jumps) {
  SearchOptions options;
  options.heuristic = h;
  options.partial_when_unreachable = partial;
  options.allow_jump_points = jumps;
  return options;
}

std::int64_t SquaredDistance(Cell a, Cell b) {
  return std::int64_t{a.x - b.x} * (a.x - b.x) + std::int64_t{a.y - b.y} * (a.y - b.y);
}

// Partial paths by jump point search (r) end where plain A*'s flood (a)
// does, at the same cost and length, up to the choice among cells of equal
// distance and cost; returns whether the end cells differ.
bool ExpectSamePartial(const TestGrid& t, Cell start, Cell goal, const PathResult& r, const PathResult& a) {
  EXPECT_EQ(r.status, a.status);
  if (a.status != SearchStatus::kPartial && a.status != SearchStatus::kFound) return false;
  EXPECT_FALSE(r.cells.empty());
  if (r.cells.empty()) return false;
  ExpectValidPath(t, r, start);
  EXPECT_EQ(SquaredDistance(r.cells.back(), goal), SquaredDistance(a.cells.back(), goal));
  EXPECT_NEAR(r.cost, a.cost, 1e-9);
  EXPECT_NEAR(r.length, a.length, 1e-9);
  return r.cells.back() != a.cells.back();
}

// Answers one query by jump point search and by plain A* and checks both
// against the oracle's optimum; returns whether the goal was reachable. One
// search serves all queries, so its packed grid is updated, not rebuilt.
bool ExpectBothOptimal(const TestGrid& t, Cell start, Cell goal, Heuristic h, bool partial,
                       const CostLayer* cost, double optimum, AstarSearch* search) {
  const PathResult r = search->Find(t.grid, start, goal, Options(h, partial, true), cost);
  const PathResult a = search->Find(t.grid, start, goal, Options(h, partial, false), cost);
  EXPECT_EQ(r.status, a.status);
  if (std::isinf(optimum)) {
    if (partial) ExpectSamePartial(t, start, goal, r, a);
    return false;
  }
  EXPECT_EQ(r.status, SearchStatus::kFound);
  if (r.status != SearchStatus::kFound) return false;
  EXPECT_EQ(r.cells.back(), goal);
  ExpectValidPath(t, r, start);
  EXPECT_NEAR(r.cost, optimum, 1e-6);
  EXPECT_NEAR(a.cost, optimum, 1e-6);
  return true;
}

TEST(JumpPointSearchTest, RandomGridsMatchDijkstraAndPlainAstar) {
  std::mt19937 rng(2024);
  AstarSearch search;
  int found = 0;
  for (int trial = 0; trial < 600; ++trial) {
    // Wide grids too, so scans cross 64-cell words.
    const TestGrid t = RandomSizedGrid(&rng, 1, trial % 3 ? 40 : 150, 0.0, 0.45);
    const Cell start = RandomCell(&rng, t.grid);
    const Cell goal = RandomCell(&rng, t.grid);
    const double optimum = OracleDistances(t.oracle, t.grid.Index(start))[t.grid.Index(goal)];
    for (Heuristic h : {Heuristic::kEuclidean, Heuristic::kOctile}) {
      for (bool partial : {false, true}) {
        SCOPED_TRACE(::testing::Message() << "trial " << trial << " heuristic " << int(h) << " partial " << partial);
        if (ExpectBothOptimal(t, start, goal, h, partial, nullptr, optimum, &search)) ++found;
      }
    }
  }
  EXPECT_GT(found, 1000);
}

// A disk of one random factor, of radius min_radius to 9, at a random cell.
void AddCostDisk(std::mt19937* rng, const PlanningGrid& grid, int min_radius, CostLayer* cost) {
  const Cell c = RandomCell(rng, grid);
  const int r = std::uniform_int_distribution<int>(min_radius, 9)(*rng);
  const float factor = std::uniform_real_distribution<float>(0.5f, 3.0f)(*rng);
  for (int y = c.y - r; y <= c.y + r; ++y)
    for (int x = c.x - r; x <= c.x + r; ++x)
      if (grid.Contains({x, y}) && (x - c.x) * (x - c.x) + (y - c.y) * (y - c.y) <= r * r)
        cost->SetFactor(grid.Index({x, y}), factor);
}

// Disks of cost factors, as algorithm B shapes them, on random obstacles:
// jump point search with the layer against weighted Dijkstra and plain A*.
TEST(JumpPointSearchTest, CostDisksMatchWeightedDijkstra) {
  std::mt19937 rng(77);
  AstarSearch search;
  int found = 0;
  for (int trial = 0; trial < 300; ++trial) {
    TestGrid t = RandomSizedGrid(&rng, 2, 90, 0.0, 0.3);
    CostLayer cost(t.grid.size());
    const int disks = std::uniform_int_distribution<int>(0, 3)(rng);
    for (int k = 0; k < disks; ++k) AddCostDisk(&rng, t.grid, 0, &cost);
    const Cell start = RandomCell(&rng, t.grid);
    const Cell goal = RandomCell(&rng, t.grid);
    // A blocked start, sometimes; the oracle counts the source as free.
    if (trial % 3 == 0) t.grid.Set(start, CellState::kObstacle);
    const double optimum = OracleDistances(t.oracle, t.grid.Index(start), cost.factors())[t.grid.Index(goal)];
    for (Heuristic h : {Heuristic::kEuclidean, Heuristic::kOctile}) {
      SCOPED_TRACE(::testing::Message() << "trial " << trial << " heuristic " << int(h));
      if (ExpectBothOptimal(t, start, goal, h, true, &cost, optimum, &search)) ++found;
    }
  }
  EXPECT_GT(found, 300);
}

// Blocked goals, goals under a disk of obstacles (the Table I world's
// obstacles often cover the goal) and free goals walled in, with and without
// cost disks: the partial path of jump point search against plain A*'s flood.
TEST(JumpPointSearchTest, PartialPathsMatchPlainAstar) {
  std::mt19937 rng(909);
  AstarSearch search;
  int partial = 0;
  int enclosed = 0;
  int other_end = 0;
  for (int trial = 0; trial < 900; ++trial) {
    TestGrid t = RandomSizedGrid(&rng, 2, trial % 4 ? 45 : 130, 0.0, 0.35);
    const Cell start = RandomCell(&rng, t.grid);
    const Cell goal = RandomCell(&rng, t.grid);
    auto block = [&](int x, int y) {
      if (!t.grid.Contains({x, y})) return;
      t.grid.Set(Cell{x, y}, CellState::kObstacle);
      t.oracle.blocked[t.grid.Index({x, y})] = 1;
    };
    const int kind = trial % 3;
    const int r = std::uniform_int_distribution<int>(0, 6)(rng);
    for (int y = goal.y - r - 1; y <= goal.y + r + 1; ++y) {
      for (int x = goal.x - r - 1; x <= goal.x + r + 1; ++x) {
        const int d2 = (x - goal.x) * (x - goal.x) + (y - goal.y) * (y - goal.y);
        if (kind == 0 && d2 == 0) block(x, y);                     // the goal only
        if (kind == 1 && d2 <= r * r) block(x, y);                 // a disk over it
        if (kind == 2 && std::max(std::abs(x - goal.x), std::abs(y - goal.y)) == r + 1) block(x, y);  // a wall
      }
    }
    CostLayer cost(t.grid.size());
    const bool weighted = trial % 2 == 1;
    if (weighted) AddCostDisk(&rng, t.grid, 1, &cost);
    const std::vector<double> dist =
        OracleDistances(t.oracle, t.grid.Index(start), weighted ? cost.factors() : std::vector<float>{});
    if (!std::isinf(dist[t.grid.Index(goal)])) continue;
    if (!t.grid.IsBlocked(goal)) ++enclosed;
    for (Heuristic h : {Heuristic::kEuclidean, Heuristic::kOctile}) {
      SCOPED_TRACE(::testing::Message() << "trial " << trial << " heuristic " << int(h));
      const CostLayer* layer = weighted ? &cost : nullptr;
      const PathResult r = search.Find(t.grid, start, goal, Options(h, true, true), layer);
      const PathResult a = search.Find(t.grid, start, goal, Options(h, true, false), layer);
      ASSERT_EQ(a.status, SearchStatus::kPartial);
      if (ExpectSamePartial(t, start, goal, r, a)) ++other_end;
      EXPECT_NEAR(r.cost, dist[t.grid.Index(r.cells.back())], 1e-6);
      EXPECT_EQ(search.Find(t.grid, start, goal, Options(h, false, true), layer).status, SearchStatus::kNoPath);
      ++partial;
    }
  }
  EXPECT_GT(partial, 600);
  EXPECT_GT(enclosed, 50);
  // Ends differ only between cells tied in distance and cost.
  EXPECT_LT(other_end, partial / 10);
  std::printf("%d partial queries, %d walled-in free goals, %d other ends of equal cost\n", partial, enclosed,
              other_end);
}

TEST(JumpPointSearchTest, OpenGridNeedsFewExpansions) {
  const PlanningGrid grid(300, 200);
  AstarSearch search;
  const PathResult r = search.Find(grid, {2, 3}, {290, 150});
  ASSERT_EQ(r.status, SearchStatus::kFound);
  EXPECT_NEAR(r.length, 147 * std::sqrt(2.0) + 141, kTolerance);
  EXPECT_EQ(r.cells.size(), 289u);  // one cell per move: 147 diagonal, 141 straight
  // Jump points only, where plain A* takes each path cell off the open list.
  EXPECT_LT(r.expanded, 20);
}

TEST(JumpPointSearchTest, BlockedStartIsLeftByOneMove) {
  std::mt19937 rng(31);
  AstarSearch search;
  for (int trial = 0; trial < 100; ++trial) {
    TestGrid t = RandomGrid(&rng, 50, 30, 0.25);
    const Cell start = RandomCell(&rng, t.grid);
    const Cell goal = RandomCell(&rng, t.grid);
    t.grid.Set(start, CellState::kObstacle);  // the oracle counts the source as free
    const double optimum = OracleDistances(t.oracle, t.grid.Index(start))[t.grid.Index(goal)];
    const PathResult r = search.Find(t.grid, start, goal);
    if (std::isinf(optimum) || start == goal) continue;
    ASSERT_EQ(r.status, SearchStatus::kFound) << "trial " << trial;
    EXPECT_NEAR(ExpectValidPath(t, r, start), optimum, kTolerance);
  }
}

}  // namespace
}  // namespace dynav
