// The checks a world file gets, for a world built in code.
#pragma once

#include "dynav/world_def.h"

namespace dynav {

// Throws InputError(world.source_path, "FIELD: message") for the first field
// out of its bounds (docs/WORLD_FORMAT.md): sizes and counts, cells outside
// the arena or blocked, a robot disk that does not fit, listed obstacles
// that overlap, speeds Box2D would clamp, planner names and types, and the
// built-in planners' parameters. The loader runs it on every world it reads
// (having reported the same problems at their keys first).
void ValidateWorld(const WorldDef& world);

}  // namespace dynav
