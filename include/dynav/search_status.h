// How a grid search ended: astar.h returns it, and a planner that searches
// reports it in its PlanDiagnostics (planner.h).
#pragma once

namespace dynav {

enum class SearchStatus {
  kFound,     // path ends at the goal
  kPartial,   // goal unreachable; path ends at the reachable cell nearest it
  kNoPath,    // goal unreachable and partial paths not asked for
  kInvalid,   // start or goal outside the grid
};

}  // namespace dynav
