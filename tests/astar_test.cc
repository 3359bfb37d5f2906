#include "dynav/astar.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "dynav/cost_layer.h"
#include "grid_oracle.h"
#include "test_grids.h"
#include "plan/astar_testing.h"
#include "plan/search_state.h"

namespace dynav {
namespace {

using testing::CheckPath;
using testing::OracleDistances;
using testing::OracleGrid;
using testing::ExpectValidPath;
using testing::RandomCell;
using testing::RandomGrid;
using testing::RandomSizedGrid;
using testing::TestGrid;

constexpr double kTolerance = 1e-9;
constexpr Heuristic kHeuristics[] = {Heuristic::kEuclidean, Heuristic::kOctile};

// The cost of a path with the cost layer's factors, recomputed from its cells.
double PathCost(const PlanningGrid& grid, const std::vector<Cell>& cells, const CostLayer& cost) {
  double total = 0.0;
  for (size_t i = 1; i < cells.size(); ++i) {
    const bool diagonal = cells[i].x != cells[i - 1].x && cells[i].y != cells[i - 1].y;
    total += (diagonal ? std::sqrt(2.0) : 1.0) * cost.Factor(grid.Index(cells[i]));
  }
  return total;
}

std::int64_t SquaredDistance(Cell a, Cell b) {
  return std::int64_t(a.x - b.x) * (a.x - b.x) + std::int64_t(a.y - b.y) * (a.y - b.y);
}

// The reachable cell nearest the goal (squared distance), ties to smaller g.
std::pair<std::int64_t, double> NearestReachable(const PlanningGrid& grid,
                                                 const std::vector<double>& dist, Cell goal) {
  std::pair<std::int64_t, double> best{std::numeric_limits<std::int64_t>::max(), 0.0};
  for (int i = 0; i < grid.size(); ++i) {
    if (std::isinf(dist[i])) continue;
    best = std::min(best, {SquaredDistance(grid.CellOf(i), goal), dist[i]});
  }
  return best;
}

TEST(AstarSearchTest, UnobstructedDiagonalMatchesThePaper) {
  const PlanningGrid grid(100, 100);
  AstarSearch search;
  for (Heuristic h : kHeuristics) {
    const PathResult r = search.Find(grid, {1, 1}, {98, 98}, {h, false});
    ASSERT_EQ(r.status, SearchStatus::kFound);
    EXPECT_NEAR(r.length, 97 * std::sqrt(2.0), kTolerance);
    EXPECT_NEAR(r.length, 137.1787, 5e-5);
    EXPECT_DOUBLE_EQ(r.cost, r.length);
    EXPECT_EQ(r.cells.size(), 98u);
    EXPECT_EQ(r.cells.front(), (Cell{1, 1}));
    EXPECT_EQ(r.cells.back(), (Cell{98, 98}));
    // Ties toward larger g keep an open grid from flooding.
    EXPECT_LT(r.expanded, 2 * 98);
  }
}

TEST(AstarSearchTest, RandomGridsMatchDijkstra) {
  std::mt19937 rng(12345);
  AstarSearch search;  // reused across sizes and queries on purpose
  int found = 0;
  int unreachable = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const TestGrid t = RandomSizedGrid(&rng, 1, 48, 0.0, 0.45);
    const Cell start = RandomCell(&rng, t.grid);
    const Cell goal = RandomCell(&rng, t.grid);
    const std::vector<double> dist = OracleDistances(t.oracle, t.grid.Index(start));
    const double optimum = dist[t.grid.Index(goal)];
    for (Heuristic h : kHeuristics) {
      SCOPED_TRACE(::testing::Message() << "trial " << trial << " heuristic " << int(h));
      const PathResult r = search.Find(t.grid, start, goal, {h, false});
      if (std::isinf(optimum)) {
        EXPECT_EQ(r.status, SearchStatus::kNoPath);
        EXPECT_TRUE(r.cells.empty());
        ++unreachable;
        continue;
      }
      ASSERT_EQ(r.status, SearchStatus::kFound);
      EXPECT_EQ(r.cells.back(), goal);
      EXPECT_NEAR(ExpectValidPath(t, r, start), optimum, kTolerance);
      EXPECT_NEAR(r.cost, optimum, kTolerance);
      ++found;
    }
  }
  // Both kinds of outcome were exercised.
  EXPECT_GT(found, 200);
  EXPECT_GT(unreachable, 50);
}

TEST(AstarSearchTest, PartialPathEndsAtTheReachableCellNearestTheGoal) {
  std::mt19937 rng(777);
  AstarSearch search;
  int partial = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const TestGrid t = RandomSizedGrid(&rng, 2, 40, 0.2, 0.5);
    const Cell start = RandomCell(&rng, t.grid);
    const Cell goal = RandomCell(&rng, t.grid);
    const std::vector<double> dist = OracleDistances(t.oracle, t.grid.Index(start));
    if (!std::isinf(dist[t.grid.Index(goal)])) continue;
    const auto [nearest_d2, nearest_g] = NearestReachable(t.grid, dist, goal);
    for (Heuristic h : kHeuristics) {
      SCOPED_TRACE(::testing::Message() << "trial " << trial << " heuristic " << int(h));
      const PathResult r = search.Find(t.grid, start, goal, {h, true});
      ASSERT_EQ(r.status, SearchStatus::kPartial);
      const double length = ExpectValidPath(t, r, start);
      EXPECT_EQ(SquaredDistance(r.cells.back(), goal), nearest_d2);
      EXPECT_NEAR(length, nearest_g, kTolerance);
      ++partial;
    }
  }
  EXPECT_GT(partial, 100);
}

TEST(AstarSearchTest, BlockedGoalIsUnreachable) {
  PlanningGrid grid(10, 10);
  grid.Set(Cell{7, 7}, CellState::kObstacle);
  AstarSearch search;
  const PathResult none = search.Find(grid, {1, 1}, {7, 7});
  EXPECT_EQ(none.status, SearchStatus::kNoPath);
  EXPECT_TRUE(none.cells.empty());

  const PathResult partial = search.Find(grid, {1, 1}, {7, 7}, {Heuristic::kEuclidean, true});
  ASSERT_EQ(partial.status, SearchStatus::kPartial);
  // An orthogonal neighbour of the goal (distance 1), reached in 5 diagonal
  // moves and one straight one; not (6,6), which is nearer the start.
  EXPECT_EQ(SquaredDistance(partial.cells.back(), {7, 7}), 1);
  EXPECT_NEAR(partial.length, 5 * std::sqrt(2.0) + 1.0, kTolerance);
}

TEST(AstarSearchTest, BlockedGoalPartialNearestByBruteForce) {
  std::mt19937 rng(99);
  AstarSearch search;
  for (int trial = 0; trial < 100; ++trial) {
    TestGrid t = RandomGrid(&rng, 30, 20, 0.3);
    const Cell start = RandomCell(&rng, t.grid);
    const Cell goal = RandomCell(&rng, t.grid);
    if (start == goal) continue;
    t.grid.Set(goal, CellState::kObstacle);
    t.oracle.blocked[t.grid.Index(goal)] = 1;
    const std::vector<double> dist = OracleDistances(t.oracle, t.grid.Index(start));
    const auto [nearest_d2, nearest_g] = NearestReachable(t.grid, dist, goal);
    EXPECT_EQ(search.Find(t.grid, start, goal).status, SearchStatus::kNoPath);
    const PathResult r = search.Find(t.grid, start, goal, {Heuristic::kOctile, true});
    ASSERT_EQ(r.status, SearchStatus::kPartial);
    EXPECT_EQ(SquaredDistance(r.cells.back(), goal), nearest_d2);
    EXPECT_NEAR(ExpectValidPath(t, r, start), nearest_g, kTolerance);
  }
}

TEST(AstarSearchTest, BlockedStartIsStillLeft) {
  PlanningGrid grid(10, 10);
  grid.Set(Cell{2, 2}, CellState::kObstacle);
  AstarSearch search;
  const PathResult r = search.Find(grid, {2, 2}, {8, 2});
  ASSERT_EQ(r.status, SearchStatus::kFound);
  EXPECT_EQ(r.cells.front(), (Cell{2, 2}));
  EXPECT_DOUBLE_EQ(r.length, 6.0);
}

TEST(AstarSearchTest, StartEqualsGoal) {
  PlanningGrid grid(5, 5);
  AstarSearch search;
  const PathResult r = search.Find(grid, {3, 3}, {3, 3});
  ASSERT_EQ(r.status, SearchStatus::kFound);
  ASSERT_EQ(r.cells.size(), 1u);
  EXPECT_EQ(r.length, 0.0);
}

TEST(AstarSearchTest, OutsideTheGridIsInvalid) {
  PlanningGrid grid(5, 5);
  AstarSearch search;
  EXPECT_EQ(search.Find(grid, {-1, 0}, {3, 3}).status, SearchStatus::kInvalid);
  EXPECT_EQ(search.Find(grid, {0, 0}, {5, 3}).status, SearchStatus::kInvalid);
  EXPECT_EQ(search.Find(PlanningGrid(), {0, 0}, {0, 0}).status, SearchStatus::kInvalid);
}

TEST(AstarSearchTest, NoCornerCutting) {
  // Two cells touching at a corner block the diagonal between them.
  PlanningGrid grid(2, 2);
  grid.Set(Cell{1, 0}, CellState::kStatic);
  grid.Set(Cell{0, 1}, CellState::kObstacle);
  AstarSearch search;
  EXPECT_EQ(search.Find(grid, {0, 0}, {1, 1}).status, SearchStatus::kNoPath);
  grid.Set(Cell{0, 1}, CellState::kFree);
  const PathResult r = search.Find(grid, {0, 0}, {1, 1});
  ASSERT_EQ(r.status, SearchStatus::kFound);
  EXPECT_DOUBLE_EQ(r.length, 2.0);
}

TEST(AstarSearchTest, CostLayerMatchesWeightedDijkstra) {
  std::mt19937 rng(4242);
  AstarSearch search;
  for (int trial = 0; trial < 200; ++trial) {
    const TestGrid t = RandomSizedGrid(&rng, 2, 40, 0.0, 0.3);
    CostLayer cost(t.grid.size());
    std::uniform_real_distribution<float> factor(0.3f, 4.0f);
    const int shaded = std::uniform_int_distribution<int>(0, t.grid.size())(rng);
    for (int k = 0; k < shaded; ++k)
      cost.SetFactor(std::uniform_int_distribution<int>(0, t.grid.size() - 1)(rng), factor(rng));
    const Cell start = RandomCell(&rng, t.grid);
    const Cell goal = RandomCell(&rng, t.grid);
    const double optimum = OracleDistances(t.oracle, t.grid.Index(start), cost.factors())[t.grid.Index(goal)];
    for (Heuristic h : kHeuristics) {
      SCOPED_TRACE(::testing::Message() << "trial " << trial << " heuristic " << int(h));
      const PathResult r = search.Find(t.grid, start, goal, {h, false}, &cost);
      if (std::isinf(optimum)) {
        EXPECT_EQ(r.status, SearchStatus::kNoPath);
        continue;
      }
      ASSERT_EQ(r.status, SearchStatus::kFound);
      ExpectValidPath(t, r, start);
      EXPECT_NEAR(r.cost, optimum, 1e-6);
      EXPECT_NEAR(PathCost(t.grid, r.cells, cost), r.cost, 1e-6);
    }
  }
}

TEST(AstarSearchTest, RepeatedQueriesAreDeterministic) {
  std::mt19937 rng(5);
  const TestGrid t = RandomGrid(&rng, 60, 60, 0.25);
  AstarSearch first;
  AstarSearch second;
  for (int k = 0; k < 20; ++k) {
    const Cell start = RandomCell(&rng, t.grid);
    const Cell goal = RandomCell(&rng, t.grid);
    const PathResult a = first.Find(t.grid, start, goal, {Heuristic::kEuclidean, true});
    const PathResult b = second.Find(t.grid, start, goal, {Heuristic::kEuclidean, true});
    const PathResult c = AstarSearch().Find(t.grid, start, goal, {Heuristic::kEuclidean, true});
    EXPECT_EQ(a.cells, b.cells);
    EXPECT_EQ(a.cells, c.cells);
    EXPECT_EQ(a.expanded, c.expanded);
  }
}

TEST(AstarSearchTest, QueryStampWrapAroundKeepsResults) {
  std::mt19937 rng(8);
  const TestGrid a = RandomGrid(&rng, 30, 30, 0.2);
  const TestGrid b = RandomGrid(&rng, 30, 30, 0.2);
  SetFirstQueryStampForTesting(kStampLimit - 3);
  AstarSearch wrapping;
  SetFirstQueryStampForTesting(0);
  AstarSearch fresh;
  // The stamp reaches its limit and wraps while queries alternate grids.
  for (int k = 0; k < 8; ++k) {
    const TestGrid& t = k % 2 ? a : b;
    const Cell start = RandomCell(&rng, t.grid);
    const Cell goal = RandomCell(&rng, t.grid);
    const PathResult x = wrapping.Find(t.grid, start, goal, {Heuristic::kOctile, true});
    const PathResult y = fresh.Find(t.grid, start, goal, {Heuristic::kOctile, true});
    EXPECT_EQ(x.status, y.status) << "query " << k;
    EXPECT_EQ(x.cells, y.cells) << "query " << k;
  }
}

TEST(AstarSearchTest, MovedSearchStillWorks) {
  AstarSearch a;
  const PlanningGrid grid(20, 20);
  a.Find(grid, {0, 0}, {19, 19});
  AstarSearch b = std::move(a);
  EXPECT_EQ(b.Find(grid, {0, 0}, {19, 0}).length, 19.0);
}

}  // namespace
}  // namespace dynav
