// What the commands that plan on a static MovingAI map (scen, plan) share.
#pragma once

#include <string>

#include "dynav/astar.h"
#include "dynav/geometry.h"
#include "dynav/movingai.h"
#include "dynav/planning_grid.h"
#include "dynav/world_def.h"

namespace dynav::cli {

// "euclidean" or "octile"; anything else is bad usage.
Heuristic ParseHeuristic(const std::string& name);

// The map's static cells as a planning grid in arena orientation (y up), the
// layout the simulator plans on.
PlanningGrid ArenaGrid(const MovingAiMap& map);

// The option text both commands show for --heuristic.
inline constexpr const char* kHeuristicHelp = "A* heuristic: euclidean or octile";

}  // namespace dynav::cli
