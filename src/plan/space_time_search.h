// Search over (cell, tick) against known obstacle motion, for planner C
// (`type: predictive`, against its prediction) and oracle O (`type: oracle`,
// against the run's true future). docs/MODEL.md, "Planners C and O".
//
// The robot's moves are every integer velocity (vx, vy) with |vx|, |vy| <=
// v_max, waiting included. A move from cell c at tick t is free when the
// simulator would not end the run on it: the disk swept from c's centre to
// the target's misses static cells and the border (SweepDiskStatic), and in
// every substep the robot's straight motion keeps its centre at least
// r_r + r_o (+ margin) from every obstacle's (SweepCircles): the very tests
// that decide crashes, with the same floating-point arguments.
//
// The search is a layered sweep of reachable sets: R_0 = {start} and R_{t+1}
// holds every cell a free move at tick t reaches from R_t, so a (cell, tick)
// is in R_t exactly when some sequence of free moves gets there. It is
// exact for this move set. Each layer is a bitset; the obstacle test of a
// move for all cells at once rasterises, per obstacle, substep and move, the
// set of start cells that collide (a capsule: robot and obstacle both move
// linearly, so the relative motion is a segment) row by row, and settles
// the few cells within 1e-7 of a capsule's edge with the exact test.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "dynav/planner.h"
#include "dynav/world_def.h"
#include "dynav/obstacle_future.h"

namespace dynav {

struct SpaceTimeQuery {
  Cell start;
  int start_tick = 0;  // the future's tick at which the robot is at start
  int horizon = 1;     // ticks searched: layers 0..horizon
  double margin = 0.0; // added to every contact distance
  // When no goal cell is reached within horizon: the cell of the deepest
  // layer with the least terminal cost (per cell index, lower is better) is
  // the path's end; null takes the first such cell.
  const std::vector<float>* terminal_cost = nullptr;
};

struct SpaceTimePath {
  bool reached = false;  // the path ends on a goal cell
  int ticks = 0;         // moves in the path: the arrival tick when reached,
                         // else the deepest non-empty layer
  std::vector<Cell> cells;          // start first, ticks + 1 cells
  std::vector<MoveCommand> moves;   // ticks moves
  int cells_swept = 0;              // sum of |R_t| over the layers (a cost measure)
};

class SpaceTimeSearch {
 public:
  // The search for a run: a copy of the compiled model's (its static tables
  // and cost-to-go made once per world, dynav/model.h), or, without a model,
  // one built from context.world.
  static std::unique_ptr<SpaceTimeSearch> ForRun(const RunContext& context);

  // The static part of the problem: the arena, the robot's disk and move set
  // and the goal region (the cells on which a run counts as reached).
  explicit SpaceTimeSearch(const WorldDef& world);

  // The earliest path to a goal cell within query.horizon ticks; else the
  // longest-surviving one (see SpaceTimeQuery::terminal_cost). extend, when
  // set, is called before a tick is read so the future can be made longer.
  SpaceTimePath Search(const ObstacleFuture& future, const SpaceTimeQuery& query,
                       const FutureExtender& extend = {});

  // The exact test of one move at future tick `tick` (what the simulator
  // decides, plus margin on the obstacle contact distance).
  bool MoveIsFree(const ObstacleFuture& future, Cell from, int move, int tick, double margin) const;
  bool StaticMoveIsFree(Cell from, int move) const;

  int move_count() const { return static_cast<int>(moves_.size()); }
  MoveCommand move(int m) const { return moves_[m]; }
  bool IsGoal(Cell c) const;
  // Obstacle-free shortest path length from every cell to the goal region
  // with this move set (infinity where none), the static cost-to-go.
  const std::vector<float>& CostToGo() const;

 private:
  using Bits = std::vector<std::uint64_t>;
  struct Box {
    int x0, y0, x1, y1;  // inclusive cell range
  };
  bool Test(const Bits& bits, Cell c) const;
  void Set(Bits* bits, Cell c) const;
  void SetRange(Bits* bits, int y, int x0, int x1) const;
  // Marks in blocked_[m] the cells whose centre lies closer than contact -
  // band to the segment q0-q1 and queues those within band of its edge.
  void RasterCapsule(const Vec2& q0, const Vec2& q1, double contact, double band, int m, const Box& box);
  void MarkObstacleMoves(const ObstacleFuture& future, int tick, double margin, const Box& box,
                         const Bits& reach);
  bool ExactObstacleHit(const ObstacleFuture& future, Cell from, int move, int tick, double margin) const;

  int width_, height_, words_per_row_;
  double robot_radius_;
  int max_speed_;
  ArenaDef arena_;
  std::vector<MoveCommand> moves_;  // shortest first, wait first
  std::vector<Bits> static_free_;   // per move: start cells whose move misses static geometry
  Bits goal_;
  mutable std::vector<float> cost_to_go_;
  // Scratch of Search: per move the start cells that meet an obstacle.
  std::vector<Bits> blocked_;
  std::vector<std::pair<Cell, int>> uncertain_;
  std::vector<Vec2> relative_;
};

}  // namespace dynav
