// Random grids shared by the A* and jump point search tests: the same
// obstacles as a PlanningGrid and as the oracle's grid.
#pragma once

#include <gtest/gtest.h>

#include <random>
#include <utility>
#include <vector>

#include "dynav/astar.h"
#include "dynav/planning_grid.h"
#include "grid_oracle.h"

namespace dynav::testing {

// The same random obstacles as a PlanningGrid and as the oracle's grid.
struct TestGrid {
  PlanningGrid grid;
  OracleGrid oracle;
};

inline TestGrid RandomGrid(std::mt19937* rng, int width, int height, double density) {
  TestGrid t{PlanningGrid(width, height), OracleGrid{width, height, {}}};
  t.oracle.blocked.assign(width * height, 0);
  std::bernoulli_distribution blocked(density);
  std::bernoulli_distribution is_static(0.5);
  for (int i = 0; i < width * height; ++i) {
    if (!blocked(*rng)) continue;
    t.grid.Set(i, is_static(*rng) ? CellState::kStatic : CellState::kObstacle);
    t.oracle.blocked[i] = 1;
  }
  return t;
}

// A grid of random sides in [min_side, max_side] and a random density in
// [min_density, max_density), drawn in that order.
inline TestGrid RandomSizedGrid(std::mt19937* rng, int min_side, int max_side, double min_density,
                                double max_density) {
  const int width = std::uniform_int_distribution<int>(min_side, max_side)(*rng);
  const int height = std::uniform_int_distribution<int>(min_side, max_side)(*rng);
  const double density = std::uniform_real_distribution<double>(min_density, max_density)(*rng);
  return RandomGrid(rng, width, height, density);
}

inline Cell RandomCell(std::mt19937* rng, const PlanningGrid& grid) {
  return Cell{std::uniform_int_distribution<int>(0, grid.width() - 1)(*rng),
              std::uniform_int_distribution<int>(0, grid.height() - 1)(*rng)};
}

inline std::vector<std::pair<int, int>> AsPairs(const std::vector<Cell>& cells) {
  std::vector<std::pair<int, int>> pairs;
  for (Cell c : cells) pairs.push_back({c.x, c.y});
  return pairs;
}

// Checks the path's cells against the oracle and returns its recomputed length.
inline double ExpectValidPath(const TestGrid& t, const PathResult& result, Cell start) {
  double length = 0.0;
  EXPECT_EQ(CheckPath(t.oracle, AsPairs(result.cells), {start.x, start.y}, &length), "");
  EXPECT_NEAR(result.length, length, 1e-9);
  return length;
}

}  // namespace dynav::testing
