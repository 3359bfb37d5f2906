// Jump point search (Harabor and Grastien 2011) for uniform-cost queries on
// the 8-connected grid without corner cutting. With that rule a diagonal move
// has no forced neighbours, so only straight scans stop at jump points and a
// diagonal scan stops where one of its two straight scans does.
#pragma once

#include <limits>

#include "dynav/geometry.h"
#include "dynav/astar.h"
#include "dynav/world_def.h"
#include "plan/blocked_bits.h"
#include "plan/search_state.h"

namespace dynav {

// A cost layer as jump point search uses it: cells near a factor other than
// 1 are expanded one move at a time, as plain A* does; scans stop at them,
// so every cell a scan passes costs 1 per move.
struct JumpCosts {
  const NearCostBits* near = nullptr;
  const float* factors = nullptr;
  double heuristic_scale = 1.0;  // min factor, so the heuristic stays admissible
};

// Searches from start to goal, a free cell of bits; costs may be null.
// Returns the goal's index when reached, else -1. Each node's entering
// direction points back along a straight or diagonal segment to its parent
// (SearchState::TracePath with jumps). *expanded counts the nodes taken off
// the open list. The search gives up (-1) once every open entry's f exceeds
// max_f, so a goal it returns then costs at most max_f.
int JumpPointSearch(const BlockedBits& bits, const JumpCosts* costs, Heuristic heuristic, Cell start,
                    Cell goal, SearchState* state, int* expanded,
                    double max_f = std::numeric_limits<double>::infinity());

}  // namespace dynav
