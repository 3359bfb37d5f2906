// The grid robot as planners of a continuous command (a velocity, a force:
// ORCA, social force) see it: its legal moves for one tick, to round the
// command to, its velocity, and the static geometry near it as segments.
#pragma once

#include <vector>

#include "dynav/astar.h"
#include "dynav/planner.h"
#include "plan/line_segment.h"

namespace dynav {

// Every integer velocity (vx, vy) with |vx|, |vy| <= robot.max_speed whose
// target cell is in the grid and free and whose straight move is free
// (StraightMoveIsFree); waiting (0, 0) is always legal. In scan order: vy
// from -max_speed up, within it vx from -max_speed up.
std::vector<MoveCommand> LegalMoves(const PlanningGrid& grid, const RobotState& robot);

// Of the legal moves, the one nearest velocity (Euclidean; of equal distance
// within 1e-12 the first in scan order).
MoveCommand NearestLegalMove(const std::vector<MoveCommand>& moves, const Vec2& velocity);

// The robot's velocity now: the last command when the robot stands where it
// led (the run went on from it), else standing. Planners that model the
// robot's own velocity (ORCA, social force) keep one per run.
class LastCommand {
 public:
  void Reset() { has_ = false; }
  Vec2 Velocity(Cell robot_cell) const {
    if (!has_ || robot_cell != Cell{from_.x + command_.vx, from_.y + command_.vy}) return Vec2::Zero();
    return Vec2(command_.vx, command_.vy);
  }
  void Record(Cell from, MoveCommand command) { has_ = true, from_ = from, command_ = command; }

 private:
  bool has_ = false;
  Cell from_;
  MoveCommand command_;
};

// Where a planner of a continuous command heads (its key `toward`): the
// goal cell's centre, straight (through walls: a wall across the way is a
// local minimum), or along a shortest path over the static cells: the
// centre of the path cell max_speed moves ahead (the goal's at the end), the
// path found by A* every tick on the planning grid without the obstacles'
// margins (the paper's e: the direction to the next corner of the route).
enum class Toward { kGoal, kPath };

class AimPoint {
 public:
  void Reset() { have_static_ = false; }
  Vec2 Aim(const PlanningGrid& grid, const RobotState& robot, Cell goal, Toward toward);
  // A* over the static cells (this run's first grid with the obstacles'
  // cells free) from `from` toward goal, partial when goal is unreachable.
  PathResult StaticPath(const PlanningGrid& grid, Cell from, Cell goal);

 private:
  bool have_static_ = false;
  PlanningGrid static_grid_;  // the first tick's grid with the obstacles' cells free
  AstarSearch search_;
};

// The static geometry within reach of centre (a point of the segment closer
// than reach): the edges of static cells that face a free cell, and the
// border's four sides (always, whatever reach).
std::vector<LineSegment> StaticEdgesNear(const PlanningGrid& grid, const Vec2& centre, double reach);

}  // namespace dynav
