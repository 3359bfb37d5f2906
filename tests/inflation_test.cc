#include "grid/inflation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace dynav {
namespace {

// Inflated exactly when the disk on the cell's centre overlaps the static
// cell or leaves the arena, recomputed here from the distances.
TEST(InflationTest, MarksTheCellsWhoseCentreDiskOverlapsStaticGeometry) {
  for (const double r : {0.3, 0.5, 0.8, 1.2, 1.6}) {
    PlanningGrid grid(9, 7);
    grid.Set(Cell{4, 3}, CellState::kStatic);
    InflateStatic(r, &grid);
    for (int y = 0; y < grid.height(); ++y) {
      for (int x = 0; x < grid.width(); ++x) {
        const Cell c{x, y};
        if (c == Cell{4, 3}) {
          EXPECT_EQ(grid.At(c), CellState::kStatic);
          continue;
        }
        const double dx = std::max(0.0, std::abs(x - 4) - 0.5), dy = std::max(0.0, std::abs(y - 3) - 0.5);
        const double to_static = std::hypot(dx, dy);
        const double to_border = std::min({x + 0.5, y + 0.5, 9 - x - 0.5, 7 - y - 0.5});
        const bool expected = to_static < r || to_border < r;
        EXPECT_EQ(grid.At(c) == CellState::kInflated, expected) << "r " << r << " cell " << x << "," << y;
        EXPECT_FALSE(grid.IsStatic(c));
      }
    }
  }
}

TEST(InflationTest, HalfCellRobotInflatesNothingAndMarksStayThroughClearObstacles) {
  PlanningGrid grid(6, 6);
  grid.Set(Cell{2, 2}, CellState::kStatic);
  InflateStatic(0.5, &grid);
  int inflated = 0;
  for (int i = 0; i < grid.size(); ++i) inflated += grid.At(i) == CellState::kInflated;
  EXPECT_EQ(inflated, 0);  // touching is not overlapping
  InflateStatic(0.8, &grid);
  grid.MarkObstacle(grid.Index(Cell{2, 3}));  // already inflated: left as it is
  grid.MarkObstacle(grid.Index(Cell{4, 4}));
  grid.ClearObstacles();
  EXPECT_EQ(grid.At(Cell{2, 3}), CellState::kInflated);
  EXPECT_EQ(grid.At(Cell{4, 4}), CellState::kFree);
  EXPECT_TRUE(grid.IsBlocked(Cell{0, 3}));  // the border row
}

}  // namespace
}  // namespace dynav
