#include "plan/grid_robot.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dynav {

std::vector<MoveCommand> LegalMoves(const PlanningGrid& grid, const RobotState& robot) {
  std::vector<MoveCommand> moves;
  const int v = robot.max_speed;
  moves.reserve(static_cast<size_t>(2 * v + 1) * (2 * v + 1));
  for (int dy = -v; dy <= v; ++dy)
    for (int dx = -v; dx <= v; ++dx) {
      const Cell to{robot.cell.x + dx, robot.cell.y + dy};
      if ((dx != 0 || dy != 0) && (!grid.Contains(to) || grid.IsBlocked(to) ||
                                   !StraightMoveIsFree(grid, robot.cell, to, robot.radius)))
        continue;
      moves.push_back(MoveCommand{dx, dy});
    }
  return moves;
}

MoveCommand NearestLegalMove(const std::vector<MoveCommand>& moves, const Vec2& velocity) {
  MoveCommand best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (const MoveCommand& m : moves) {
    const double d = (Vec2(m.vx, m.vy) - velocity).norm();
    if (d < best_distance - 1e-12) best = m, best_distance = d;
  }
  return best;
}

PathResult AimPoint::StaticPath(const PlanningGrid& grid, Cell from, Cell goal) {
  if (!have_static_) {
    // Static and inflated cells never change in a run; the obstacles' do.
    static_grid_.Resize(grid.width(), grid.height());
    for (int i = 0; i < grid.size(); ++i)
      static_grid_.Set(i, grid.At(i) == CellState::kObstacle ? CellState::kFree : grid.At(i));
    have_static_ = true;
  }
  SearchOptions options;
  options.partial_when_unreachable = true;
  return search_.Find(static_grid_, from, goal, options);
}

Vec2 AimPoint::Aim(const PlanningGrid& grid, const RobotState& robot, Cell goal, Toward toward) {
  if (toward == Toward::kGoal) return CellCentre(goal);
  const PathResult path = StaticPath(grid, robot.cell, goal);
  if (path.cells.size() < 2) return CellCentre(goal);
  return CellCentre(path.cells[std::min(static_cast<size_t>(robot.max_speed), path.cells.size() - 1)]);
}

std::vector<LineSegment> StaticEdgesNear(const PlanningGrid& grid, const Vec2& centre, double reach) {
  const double w = grid.width(), h = grid.height();
  std::vector<LineSegment> edges = {{Vec2(0, 0), Vec2(w, 0)}, {Vec2(w, 0), Vec2(w, h)},
                                    {Vec2(w, h), Vec2(0, h)}, {Vec2(0, h), Vec2(0, 0)}};
  const int x0 = std::max(0, static_cast<int>(std::floor(centre.x() - reach)));
  const int x1 = std::min(grid.width() - 1, static_cast<int>(std::floor(centre.x() + reach)));
  const int y0 = std::max(0, static_cast<int>(std::floor(centre.y() - reach)));
  const int y1 = std::min(grid.height() - 1, static_cast<int>(std::floor(centre.y() + reach)));
  // A side of a static cell is an edge when the cell beyond it is in the
  // grid and not static (the border covers the grid's outer sides).
  const auto open = [&grid](int x, int y) { return grid.Contains(Cell{x, y}) && !grid.IsStatic(Cell{x, y}); };
  const auto add = [&](const Vec2& a, const Vec2& b) {
    const LineSegment s{a, b};
    if ((NearestOnSegment(s, centre) - centre).norm() < reach) edges.push_back(s);
  };
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      if (!grid.IsStatic(Cell{x, y})) continue;
      if (open(x, y - 1)) add(Vec2(x, y), Vec2(x + 1, y));
      if (open(x + 1, y)) add(Vec2(x + 1, y), Vec2(x + 1, y + 1));
      if (open(x, y + 1)) add(Vec2(x + 1, y + 1), Vec2(x, y + 1));
      if (open(x - 1, y)) add(Vec2(x, y + 1), Vec2(x, y));
    }
  return edges;
}

}  // namespace dynav
