// What `dynav check` adds to loading: the checks `dynav run` makes only
// once it starts the runs.
#pragma once

#include "dynav/world_def.h"

namespace dynav {

// Places the obstacles of every run the world asks for (runs 0 .. runs-1),
// exactly as the runs will, and throws the InputError the failing run would
// throw. Exact, not conservative: it succeeds iff every run can start.
void CheckEveryRunPlaces(const WorldDef& world);

}  // namespace dynav
