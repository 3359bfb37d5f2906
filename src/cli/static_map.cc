#include "cli/static_map.h"

#include "dynav/input_error.h"

namespace dynav::cli {

Heuristic ParseHeuristic(const std::string& name) {
  if (name == "euclidean") return Heuristic::kEuclidean;
  if (name == "octile") return Heuristic::kOctile;
  throw InputError("dynav", "--heuristic expects euclidean or octile, got '" + name + "'");
}

PlanningGrid ArenaGrid(const MovingAiMap& map) {
  PlanningGrid grid(map.width, map.height);
  grid.ResetToStatic(map.arena_blocked);
  return grid;
}

}  // namespace dynav::cli
