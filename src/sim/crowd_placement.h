// Where a crowd's agents start and what goals they head for, in run k of a
// world: a function of (world, seed, k), like the ballistic obstacles'
// placement (docs/MODEL.md, "Crowds").
#pragma once

#include <vector>

#include "dynav/world_def.h"

namespace dynav {

// Every agent's start, goal and radius, in id order. Throws InputError when
// random placement finds no room.
std::vector<AgentSpec> PlaceAgents(const WorldDef& world, int run_index);

}  // namespace dynav
