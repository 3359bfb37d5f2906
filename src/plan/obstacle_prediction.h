// Planner C's model of the sensed obstacles' motion: each keeps its sensed
// velocity, reflects elastically off the border and static cells, and
// collides elastically with the other sensed obstacles. Obstacles it does
// not sense are not predicted (replanning every tick and the margin absorb
// them).
#pragma once

#include <vector>

#include "dynav/planner.h"
#include "dynav/world_def.h"
#include "dynav/obstacle_future.h"

namespace dynav {

// The sensed obstacles' centres at every substep boundary of the next
// `ticks` ticks, boundary 0 being where they were sensed.
ObstacleFuture PredictObstacles(const std::vector<SensedObstacle>& sensed, const ArenaDef& arena,
                                int substeps, int ticks);

// C's "predicted" overlay: each sensed obstacle's predicted centres over
// ticks 0..horizon of future (PredictObstacles'), its disk at the end.
Overlay PredictedPathsOverlay(const ObstacleFuture& future, const std::vector<SensedObstacle>& sensed, int horizon);

}  // namespace dynav
