#include "plan/search_state.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace dynav {
namespace {

constexpr int kWidth = 10;

// Closes index with g, entered by direction.
void Close(SearchState* state, int index, double g, int direction) {
  Node& n = state->Touch(index);
  state->SetParent(n, g, direction);
  n.key |= kClosed;
}

TEST(SearchStateTest, TraceFillsTheCellsOfJumpSegments) {
  SearchState state(0);
  state.BeginQuery(kWidth * kWidth);
  const int start = 1 * kWidth + 1;  // (1, 1)
  state.SetStart(start);
  state.node(start).key |= kClosed;
  // (1, 1) -> 3 diagonal moves -> (4, 4) -> 4 moves east -> (8, 4).
  Close(&state, 4 * kWidth + 4, 3 * kSqrt2, DirectionOf(1, 1));
  Close(&state, 4 * kWidth + 8, 3 * kSqrt2 + 4 * 1.0, DirectionOf(1, 0));
  std::vector<Cell> cells;
  double length = 0.0;
  state.TracePath(kWidth, 4 * kWidth + 8, true, nullptr, &cells, &length);
  const std::vector<Cell> expected = {{1, 1}, {2, 2}, {3, 3}, {4, 4}, {5, 4}, {6, 4}, {7, 4}, {8, 4}};
  EXPECT_EQ(cells, expected);
  EXPECT_NEAR(length, 3 * std::sqrt(2.0) + 4, 1e-12);
}

TEST(SearchStateTest, NewQueryForgetsTheLastOne) {
  SearchState state(0);
  state.BeginQuery(kWidth * kWidth);
  Close(&state, 5, 2.0, 0);
  EXPECT_TRUE(state.Seen(5));
  state.BeginQuery(kWidth * kWidth);
  EXPECT_FALSE(state.Seen(5));
  EXPECT_TRUE(std::isinf(state.Touch(5).g));
  EXPECT_EQ(state.node(5).key & kClosed, 0u);
}

}  // namespace
}  // namespace dynav
