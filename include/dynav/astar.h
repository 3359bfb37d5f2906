// A* on an 8-connected grid: move cost 1 straight, sqrt(2) diagonal, no corner
// cutting (a diagonal move needs both orthogonal neighbours free).
//
// One AstarSearch is reused across queries: its per-cell state is stamped with
// a query number, so a query never clears the whole grid.
// When one is destroyed, the next AstarSearch created on the same thread
// takes over its buffers (a batch creates a planner per run).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "dynav/geometry.h"
#include "dynav/planning_grid.h"
#include "dynav/search_status.h"

namespace dynav {

class CostLayer;

// The A* estimate of the distance to go: the straight line, or the octile
// distance (the exact 8-connected length on an open grid).
enum class Heuristic { kEuclidean, kOctile };

struct SearchOptions {
  Heuristic heuristic = Heuristic::kEuclidean;
  // When the goal cannot be reached, return the path to the reached cell
  // nearest the goal (Euclidean) instead of no path.
  bool partial_when_unreachable = false;
  // Without a cost layer, search by jump point search: the same optimal
  // length from far fewer open-list operations, though the path may be
  // another of the equally short ones. false forces plain A*.
  bool allow_jump_points = true;
};

struct PathResult {
  SearchStatus status = SearchStatus::kNoPath;
  std::vector<Cell> cells;  // start first; empty when there is no path
  double cost = 0.0;        // sum of move costs, cost-layer factors included
  double length = 0.0;      // geometric length of the path
  int expanded = 0;         // nodes taken off the open list
};

class AstarSearch {
 public:
  AstarSearch();
  ~AstarSearch();
  AstarSearch(AstarSearch&&) noexcept;
  AstarSearch& operator=(AstarSearch&&) noexcept;

  // Shortest path from start to goal. The start cell is always enterable (the
  // robot stands there even when an obstacle's margin covers it); the goal is
  // not, when blocked. cost, when given, multiplies the cost of entering each
  // cell by its factor.
  PathResult Find(const PlanningGrid& grid, Cell start, Cell goal,
                  const SearchOptions& options = {}, const CostLayer* cost = nullptr);

  // Budget of search state kept per grid cell, the open list aside (now 12
  // bytes of node, and for jump point search a byte of the last grid seen and
  // 4 bits of packed grid and cost-layer marks).
  static constexpr int kBytesPerCell = 16;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dynav
