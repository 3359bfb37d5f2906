// A lower bound on the length of any path of a continuous robot's centre
// from a point to the goal region around the static cells: the exact
// shortest path (any angle) among the blocked squares, by a visibility
// graph over their corners. The state lattice's exact heuristic
// (plan/state_lattice.cc) uses it so that O's A* sees walls.
// docs/MODEL.md, "Continuous robots: the state lattice".
#pragma once

#include <cstdint>
#include <vector>

#include "dynav/geometry.h"
#include "dynav/world_def.h"

namespace dynav {

class GeodesicBound {
 public:
  // goal_radius: every point of the goal region lies within it of goal.
  GeodesicBound(const ArenaDef& arena, const Vec2& goal, double goal_radius);

  // At most the length of every path from position that stays in the arena,
  // keeps off the blocked squares and ends within goal_radius of goal; 0 where
  // nothing is known (no static cells, a blocked cell, outside the arena).
  // Builds the visibility graph on first use (C never asks) and caches one
  // value per cell, computed on first use.
  double LowerBound(const Vec2& position);

 private:
  void Build();
  bool Visible(const Vec2& a, const Vec2& b) const;
  double CentreDistance(int cell);
  bool IsBlocked(int x, int y) const;

  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> blocked_;  // the arena's, minus the cells that meet the goal disk
  Vec2 goal_;
  double goal_radius_;
  bool built_ = false;
  bool active_ = false;
  std::vector<Vec2> corners_;        // where a shortest path may bend
  std::vector<double> corner_dist_;  // shortest path from each corner to goal
  std::vector<float> cell_dist_;     // per cell: from its centre to goal; negative until computed
};

}  // namespace dynav
