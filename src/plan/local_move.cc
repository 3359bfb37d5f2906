// Turning a path into one tick's move (the paper's "local map": the cells
// reachable at v_max from the robot's cell).
#include <cstdlib>

#include "dynav/planner.h"

namespace dynav {
namespace {

int ChebyshevDistance(Cell a, Cell b) { return std::max(std::abs(a.x - b.x), std::abs(a.y - b.y)); }

// Whether the open segment between the centres of from and to passes only
// through free cells (from itself excepted: the robot stands there). Sampled
// at offsets that avoid landing exactly on cell boundaries.
bool SegmentIsFree(const PlanningGrid& grid, Cell from, Cell to) {
  const int span = ChebyshevDistance(from, to);
  if (span <= 1) return true;  // a path step: A* already checked it
  const Vec2 a = CellCentre(from), b = CellCentre(to);
  const int samples = 16 * span;
  for (int k = 0; k < samples; ++k) {
    const double t = (k + 0.5) / samples;
    const Cell c = CellAt(a + t * (b - a));
    if (c == from) continue;
    if (!grid.Contains(c) || grid.IsBlocked(c)) return false;
  }
  return true;
}

}  // namespace

MoveCommand FarthestReachableMove(const PlanningGrid& grid, const std::vector<Cell>& path,
                                  int max_speed) {
  if (path.size() < 2) return MoveCommand{};
  const Cell from = path[0];
  size_t last = 0;
  while (last + 1 < path.size() && ChebyshevDistance(from, path[last + 1]) <= max_speed) ++last;
  while (last > 1 && !SegmentIsFree(grid, from, path[last])) --last;
  return MoveCommand{path[last].x - from.x, path[last].y - from.y};
}

}  // namespace dynav
