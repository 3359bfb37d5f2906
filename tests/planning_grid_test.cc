#include "dynav/planning_grid.h"

#include <gtest/gtest.h>

#include <random>

#include "grid/rasterizer.h"

namespace dynav {
namespace {

TEST(PlanningGridTest, MarkObstacleLeavesStaticAndMarkedCells) {
  PlanningGrid grid(4, 4);
  std::vector<std::uint8_t> blocked(16, 0);
  blocked[5] = 1;
  grid.ResetToStatic(blocked);
  grid.MarkObstacle(5);
  grid.MarkObstacle(6);
  grid.MarkObstacle(6);
  EXPECT_EQ(grid.At(5), CellState::kStatic);
  EXPECT_EQ(grid.At(6), CellState::kObstacle);
  grid.ClearObstacles();
  EXPECT_EQ(grid.At(5), CellState::kStatic);
  EXPECT_EQ(grid.At(6), CellState::kFree);
}

// Tick after tick, clearing only last tick's marks gives exactly the grid a
// full reset gives: no ghost cells, static cells kept.
TEST(PlanningGridTest, ClearObstaclesEqualsFullReset) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> x(-3.0, 43.0), y(-3.0, 33.0), radius(0.2, 5.0);
  std::bernoulli_distribution wall(0.15);
  const int width = 40, height = 30;
  std::vector<std::uint8_t> blocked(width * height);
  for (auto& b : blocked) b = wall(rng) ? 1 : 0;
  PlanningGrid incremental(width, height);
  incremental.ResetToStatic(blocked);
  PlanningGrid full(width, height);
  for (int tick = 0; tick < 300; ++tick) {
    std::vector<SensedObstacle> obstacles(static_cast<size_t>(tick % 7));
    for (auto& o : obstacles) o = SensedObstacle{0, Vec2(x(rng), y(rng)), Vec2::Zero(), radius(rng)};
    incremental.ClearObstacles();
    RasterizeObstacles(obstacles, 0.5, &incremental);
    full.ResetToStatic(blocked);
    RasterizeObstacles(obstacles, 0.5, &full);
    ASSERT_EQ(incremental.cells(), full.cells()) << "tick " << tick;
  }
}

}  // namespace
}  // namespace dynav
