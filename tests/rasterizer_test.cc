#include "grid/rasterizer.h"

#include <gtest/gtest.h>

#include <random>

namespace dynav {
namespace {

TEST(RasterizerTest, MarksExactlyTheCellsWhoseCentreIsWithinReach) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-2.0, 32.0), rad(0.2, 4.0);
  PlanningGrid grid(30, 20);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<SensedObstacle> obstacles;
    for (int k = 0; k < 3; ++k) obstacles.push_back({k, Vec2(pos(rng), pos(rng) * 0.6), Vec2::Zero(), rad(rng)});
    const double extra = 1.0;
    grid.ResetToStatic({});
    RasterizeObstacles(obstacles, extra, &grid);
    for (int y = 0; y < grid.height(); ++y) {
      for (int x = 0; x < grid.width(); ++x) {
        bool covered = false;
        for (const auto& o : obstacles)
          covered |= (CellCentre(Cell{x, y}) - o.position).norm() < o.radius + extra;
        EXPECT_EQ(grid.At(Cell{x, y}) == CellState::kObstacle, covered) << x << "," << y;
      }
    }
  }
}

TEST(RasterizerTest, ResetLeavesNoGhostCellsAndKeepsStaticCells) {
  PlanningGrid grid(10, 10);
  std::vector<std::uint8_t> blocked(100, 0);
  blocked[3 * 10 + 3] = 1;
  grid.ResetToStatic(blocked);
  RasterizeObstacles({{0, Vec2(7, 7), Vec2::Zero(), 1.5}}, 1.0, &grid);
  EXPECT_TRUE(grid.IsBlocked(Cell{7, 7}));
  grid.ResetToStatic(blocked);
  RasterizeObstacles({{0, Vec2(1.5, 8.5), Vec2::Zero(), 0.5}}, 0.1, &grid);
  EXPECT_FALSE(grid.IsBlocked(Cell{7, 7}));
  EXPECT_TRUE(grid.IsStatic(Cell{3, 3}));
  int obstacle_cells = 0;
  for (CellState s : grid.cells()) obstacle_cells += s == CellState::kObstacle;
  EXPECT_EQ(obstacle_cells, 1);  // only (1,8): its neighbours' centres are 1.0 away
  EXPECT_TRUE(grid.IsBlocked(Cell{1, 8}));
}

}  // namespace
}  // namespace dynav
