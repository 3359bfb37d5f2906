// SPL, success weighted by path length (Anderson et al. 2018, "On
// evaluation of embodied navigation agents"): docs/STATISTICS.md.
#pragma once

#include "dynav/run_record.h"
#include "dynav/world_def.h"

namespace dynav {

// The shortest distance from the start to a cell on which the run counts as
// reached, over the robot's own moves (integer velocities up to v_max, each
// as long as its straight segment) with no moving obstacles, static cells
// and the border respected as the simulator does. Infinity when there is
// none; 0 when the start already counts as reached.
double FreeShortestDistance(const WorldDef& world);

// shortest / max(shortest, distance) for a reached run, else 0 (and 1 for a
// run that starts on its goal).
double Spl(double shortest, const RunRecord& record);

}  // namespace dynav
