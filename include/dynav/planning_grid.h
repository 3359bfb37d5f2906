// The planning grid: which cells the planner may enter this tick.
#pragma once

#include <cassert>
#include <cstdint>
#include <vector>

#include "dynav/geometry.h"

namespace dynav {

enum class CellState : std::uint8_t {
  kFree = 0,
  kStatic = 1,    // a blocked cell of the map; never changes during a run
  kObstacle = 2,  // covered by a sensed moving obstacle this tick
  // Not static, but the robot's disk on its centre would overlap a static
  // cell or the border: the robot's configuration space (src/grid/inflation.h).
  kInflated = 3,
};

class PlanningGrid {
 public:
  PlanningGrid() = default;
  PlanningGrid(int width, int height) { Resize(width, height); }

  void Resize(int width, int height) {
    width_ = width;
    height_ = height;
    cells_.assign(static_cast<size_t>(width) * height, CellState::kFree);
    marked_.clear();
  }

  int width() const { return width_; }
  int height() const { return height_; }
  int size() const { return width_ * height_; }

  bool Contains(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_; }
  int Index(Cell c) const {
    assert(Contains(c));
    return c.y * width_ + c.x;
  }
  Cell CellOf(int index) const { return Cell{index % width_, index / width_}; }

  CellState At(int index) const { return cells_[index]; }
  // All cells, row-major (index y * width + x), size() of them.
  const CellState* data() const { return cells_.data(); }
  CellState At(Cell c) const { return cells_[Index(c)]; }
  bool IsBlocked(int index) const { return cells_[index] != CellState::kFree; }
  bool IsBlocked(Cell c) const { return IsBlocked(Index(c)); }
  bool IsStatic(Cell c) const { return At(c) == CellState::kStatic; }

  void Set(int index, CellState s) { cells_[index] = s; }
  void Set(Cell c, CellState s) { cells_[Index(c)] = s; }

  // Clears every cell, then marks the static cells (blocked[i] != 0), so no
  // cell marked by an earlier tick survives. blocked may be empty (no map).
  void ResetToStatic(const std::vector<std::uint8_t>& blocked) {
    marked_.clear();
    if (blocked.empty()) {
      cells_.assign(cells_.size(), CellState::kFree);
      return;
    }
    assert(blocked.size() == cells_.size());
    for (size_t i = 0; i < cells_.size(); ++i)
      cells_[i] = blocked[i] ? CellState::kStatic : CellState::kFree;
  }

  // Marks a free cell as covered by a sensed obstacle and remembers it, so
  // ClearObstacles can free it again; other cells are left as they are.
  void MarkObstacle(int index) {
    if (cells_[index] != CellState::kFree) return;
    cells_[index] = CellState::kObstacle;
    marked_.push_back(index);
  }

  // Frees the cells MarkObstacle marked since the last reset: after
  // ResetToStatic and MarkObstacle calls only, the grid ResetToStatic would
  // give, at a cost proportional to the marked cells rather than the grid.
  void ClearObstacles() {
    for (const int index : marked_) cells_[index] = CellState::kFree;
    marked_.clear();
  }

  const std::vector<CellState>& cells() const { return cells_; }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<CellState> cells_;
  std::vector<int> marked_;  // cells MarkObstacle set, for ClearObstacles
};

}  // namespace dynav
