// Distance estimates to the goal for A* and jump point search.
#pragma once

#include <cmath>
#include <cstdlib>

#include "dynav/world_def.h"
#include "plan/search_state.h"

namespace dynav {

template <Heuristic kHeuristic>
double BaseHeuristic(int dx, int dy) {
  const double ax = std::abs(dx);
  const double ay = std::abs(dy);
  if constexpr (kHeuristic == Heuristic::kEuclidean) {
    return std::sqrt(ax * ax + ay * ay);
  } else {
    return ax > ay ? ax + (kSqrt2 - 1.0) * ay : ay + (kSqrt2 - 1.0) * ax;
  }
}

}  // namespace dynav
