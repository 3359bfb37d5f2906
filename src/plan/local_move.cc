// Turning a path into one tick's move (the paper's "local map": the cells
// reachable at v_max from the robot's cell).
#include <algorithm>
#include <cstdlib>

#include "collision/swept_box.h"
#include "dynav/planner.h"

namespace dynav {
namespace {

int ChebyshevDistance(Cell a, Cell b) { return std::max(std::abs(a.x - b.x), std::abs(a.y - b.y)); }

bool IsFree(const PlanningGrid& grid, Cell c, Cell from) {
  return c == from || (grid.Contains(c) && !grid.IsBlocked(c));
}

// Whether the segment between the centres of from and to passes only through
// free cells (from itself excepted: the robot stands there), sampled at
// offsets that avoid landing exactly on cell boundaries, and, where it passes
// exactly through a grid corner, all four cells around the corner are free:
// the robot's disk covers them there. This is A*'s no-corner-cutting rule for
// moves that skip path cells: the path (0,0), (0,1), (1,1) around a blocked
// (1,0) must not become the diagonal (0,0) -> (1,1).
bool SegmentIsFree(const PlanningGrid& grid, Cell from, Cell to) {
  const int span = ChebyshevDistance(from, to);
  if (span == 0) return true;
  const Vec2 a = CellCentre(from), b = CellCentre(to);
  const int samples = 16 * span;
  for (int k = 0; k < samples; ++k) {
    const double t = (k + 0.5) / samples;
    if (!IsFree(grid, CellAt(a + t * (b - a)), from)) return false;
  }
  // In doubled coordinates centres are odd and corners even, so the test for
  // a corner on the segment is exact integer arithmetic.
  const int ax = 2 * from.x + 1, ay = 2 * from.y + 1, dx = 2 * (to.x - from.x), dy = 2 * (to.y - from.y);
  for (int i = std::min(from.x, to.x) + 1; i <= std::max(from.x, to.x); ++i) {
    for (int j = std::min(from.y, to.y) + 1; j <= std::max(from.y, to.y); ++j) {
      if (dx * (2 * j - ay) != dy * (2 * i - ax)) continue;
      for (const Cell c : {Cell{i - 1, j - 1}, Cell{i, j - 1}, Cell{i - 1, j}, Cell{i, j}})
        if (!IsFree(grid, c, from)) return false;
    }
  }
  return true;
}

// Whether the robot's disk, swept along the move, keeps clear of every static
// cell and of the border (exactly; touching is allowed). Inflated cells are
// not walls: the disk may pass over them.
bool DiskSweepIsClear(const PlanningGrid& grid, Cell from, Cell to, double radius) {
  return !SweepDiskStatic(CellCentre(from), CellCentre(to), radius, grid.width(), grid.height(),
                          [&grid](int x, int y) { return grid.IsStatic(Cell{x, y}); })
              .hit;
}

}  // namespace

bool StraightMoveIsFree(const PlanningGrid& grid, Cell from, Cell to, double robot_radius) {
  return SegmentIsFree(grid, from, to) && DiskSweepIsClear(grid, from, to, robot_radius);
}

MoveCommand FarthestReachableMove(const PlanningGrid& grid, const std::vector<Cell>& path,
                                  int max_speed, double robot_radius) {
  if (path.size() < 2) return MoveCommand{};
  const Cell from = path[0];
  size_t last = 0;
  while (last + 1 < path.size() && ChebyshevDistance(from, path[last + 1]) <= max_speed) ++last;
  const auto clear = [&](size_t i) { return DiskSweepIsClear(grid, from, path[i], robot_radius); };
  while (last > 1 && !(SegmentIsFree(grid, from, path[last]) && clear(last))) --last;
  // A* never cuts a corner, so one step along the path is clear of static
  // cells; if it were not, waiting is.
  if (last == 1 && !clear(1)) last = 0;
  return MoveCommand{path[last].x - from.x, path[last].y - from.y};
}

}  // namespace dynav
