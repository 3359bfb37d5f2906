#include "sim/placement_check.h"

#include "dynav/simulation.h"

namespace dynav {

void CheckEveryRunPlaces(const WorldDef& world) {
  // Listed obstacles are the same in every run (the loader checked them).
  const int runs = world.obstacles.has_list ? 1 : world.runs;
  for (int run = 0; run < runs; ++run) PlaceObstacles(world, run);
}

}  // namespace dynav
