#include "plan/blocked_bits.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <random>
#include <vector>

#include "test_grids.h"

namespace dynav {
namespace {

bool Outside(const PlanningGrid& g, int x, int y) { return !g.Contains(Cell{x, y}); }
bool BlockedAt(const PlanningGrid& g, int x, int y) { return Outside(g, x, y) || g.IsBlocked(Cell{x, y}); }

TEST(BlockedBitsTest, RowsAndColumnsMatchTheGridInsideAndOut) {
  std::mt19937 rng(3);
  BlockedBits bits;  // reused across sizes on purpose
  for (int trial = 0; trial < 60; ++trial) {
    const int width = std::uniform_int_distribution<int>(1, 200)(rng);
    const int height = std::uniform_int_distribution<int>(1, 200)(rng);
    const PlanningGrid grid = testing::RandomGrid(&rng, width, height, 0.3).grid;
    bits.Build(grid);
    for (int y = -1; y <= height; ++y)
      for (int x = -1; x <= width + 64; ++x) {
        if (y >= 0 && y < height) ASSERT_EQ(bits.rows().Blocked(y, x), BlockedAt(grid, x, y)) << x << "," << y;
        if (x <= width) ASSERT_EQ(bits.cols().Blocked(x, y), BlockedAt(grid, x, y)) << x << "," << y;
      }
  }
}

TEST(BlockedBitsTest, RebuildOfTheSameSizeFollowsChanges) {
  std::mt19937 rng(5);
  PlanningGrid grid = testing::RandomGrid(&rng, 130, 70, 0.2).grid;
  BlockedBits bits;
  bits.Build(grid);
  std::uniform_int_distribution<int> cell(0, grid.size() - 1);
  for (int round = 0; round < 20; ++round) {
    for (int k = 0; k < 50; ++k) grid.Set(cell(rng), k % 2 ? CellState::kFree : CellState::kObstacle);
    bits.Build(grid);
    for (int y = 0; y < grid.height(); ++y)
      for (int x = 0; x < grid.width(); ++x) {
        ASSERT_EQ(bits.rows().Blocked(y, x), grid.IsBlocked(Cell{x, y}));
        ASSERT_EQ(bits.cols().Blocked(x, y), grid.IsBlocked(Cell{x, y}));
      }
  }
}

TEST(NearCostBitsTest, MarksCellsWithinOneMoveOfTouchedCells) {
  std::mt19937 rng(6);
  NearCostBits near;
  for (int trial = 0; trial < 40; ++trial) {
    // Sizes repeat, so some calls clear the marks of the last one.
    const int width = trial % 4 == 0 ? 70 : std::uniform_int_distribution<int>(1, 140)(rng);
    const int height = trial % 4 == 0 ? 65 : std::uniform_int_distribution<int>(1, 140)(rng);
    std::vector<int> touched;
    const int count = std::uniform_int_distribution<int>(0, 40)(rng);
    for (int k = 0; k < count; ++k) touched.push_back(std::uniform_int_distribution<int>(0, width * height - 1)(rng));
    near.Mark(touched, width, height);
    for (int y = -1; y <= height; ++y)
      for (int x = -1; x <= width; ++x) {
        bool expected = false;
        for (int i : touched)
          expected |= x >= 0 && y >= 0 && x < width && y < height && std::abs(i % width - x) <= 1 &&
                      std::abs(i / width - y) <= 1;
        ASSERT_EQ(near.rows().Blocked(y, x), expected) << x << "," << y;
        ASSERT_EQ(near.cols().Blocked(x, y), expected) << x << "," << y;
      }
  }
}

// The scans against a cell-by-cell walk along each row.
TEST(BlockedBitsTest, ScansStopAtTheFirstBlockedOrForcedCell) {
  std::mt19937 rng(4);
  BlockedBits bits;
  for (int trial = 0; trial < 40; ++trial) {
    const int width = std::uniform_int_distribution<int>(1, 150)(rng);
    const int height = std::uniform_int_distribution<int>(1, 20)(rng);
    const double density = std::uniform_real_distribution<double>(0.0, 0.5)(rng);
    const PlanningGrid grid = testing::RandomGrid(&rng, width, height, density).grid;
    bits.Build(grid);
    for (int y = 0; y < height; ++y) {
      for (int from = 0; from < width; ++from) {
        for (int step = -1; step <= 1; step += 2) {
          int p = from;
          bool forced = false;
          for (;; p += step) {
            if (BlockedAt(grid, p, y)) break;
            forced = (!BlockedAt(grid, p, y - 1) && BlockedAt(grid, p - step, y - 1)) ||
                     (!BlockedAt(grid, p, y + 1) && BlockedAt(grid, p - step, y + 1));
            if (forced) break;
          }
          bool got_forced = false;
          const int got = step > 0 ? bits.rows().ScanForward(y, from, &got_forced)
                                   : bits.rows().ScanBackward(y, from, &got_forced);
          ASSERT_EQ(got, p) << "row " << y << " from " << from << " step " << step;
          ASSERT_EQ(got_forced, forced) << "row " << y << " from " << from << " step " << step;
        }
      }
    }
  }
}

}  // namespace
}  // namespace dynav
