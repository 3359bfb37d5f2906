#include "plan/jump_point_search.h"

#include <cassert>
#include <cstdint>

#include "plan/heuristic.h"

namespace dynav {
namespace {

// Open-list entries of deferred scans carry the scan's direction plus one
// above the row bits.
constexpr int kRayShift = 16;
constexpr int kRowMask = (1 << kRayShift) - 1;

template <Heuristic kHeuristic, bool kWeighted>
class JumpSearch {
 public:
  JumpSearch(const BlockedBits& bits, const JumpCosts* costs, Cell goal, SearchState* state)
      : rows_(bits.rows()),
        cols_(bits.cols()),
        near_rows_(kWeighted ? &costs->near->rows() : nullptr),
        near_cols_(kWeighted ? &costs->near->cols() : nullptr),
        factors_(kWeighted ? costs->factors : nullptr),
        heuristic_scale_(kWeighted ? costs->heuristic_scale : 1.0),
        width_(rows_.length()),
        goal_(goal),
        state_(state) {}

  int Run(Cell start, double max_f, int* expanded) {
    const int goal_index = goal_.y * width_ + goal_.x;
    const int start_index = start.y * width_ + start.x;
    OpenList& open = state_->open();
    state_->SetStart(start_index);
    open.Push(Heuristic(start.x, start.y), 0.0, start_index, start.y);
    int count = 0;
    while (!open.empty()) {
      const OpenEntry entry = open.Pop();
      if (entry.f > max_f) break;
      const int y = entry.y & kRowMask;
      if (entry.y > kRowMask) {
        // A deferred scan from a closed node.
        const int direction = (entry.y >> kRayShift) - 1;
        const Node& origin = state_->node(entry.index);
        Jump(entry.index - y * width_, y, origin.g, kDx[direction], kDy[direction]);
        continue;
      }
      Node& node = state_->node(entry.index);
      if (node.key & kClosed) continue;  // a stale duplicate
      node.key |= kClosed;
      ++count;
      if (entry.index == goal_index) {
        *expanded = count;
        return goal_index;
      }
      Expand(entry.index - y * width_, y, node.g, node.key & kDirectionMask);
    }
    *expanded = count;
    return -1;
  }

 private:
  double Heuristic(int x, int y) const {
    return heuristic_scale_ * BaseHeuristic<kHeuristic>(goal_.x - x, goal_.y - y);
  }
  bool Blocked(int x, int y) const { return rows_.Blocked(y, x); }
  bool NearCost(int x, int y) const { return kWeighted && near_rows_->Blocked(y, x); }

  // Bits 0-2: cells x - 1, x, x + 1 of line y blocked (outside reads as blocked).
  unsigned Three(int y, int x) const {
    const std::uint64_t* line = rows_.Line(y);
    const int w = x >> 6;
    const int b = x & 63;
    const std::uint64_t word = line[w];
    const unsigned left = b != 0 ? static_cast<unsigned>(word >> (b - 1)) & 1u : static_cast<unsigned>(line[w - 1] >> 63);
    const unsigned mid = static_cast<unsigned>(word >> b) & 1u;
    const unsigned right = b != 63 ? static_cast<unsigned>(word >> (b + 1)) & 1u : static_cast<unsigned>(line[w + 1]) & 1u;
    return left | (mid << 1) | (right << 2);
  }

  // One move to each free neighbour, at its cost factor. The 3 x 3 block
  // around (x, y) is read once: bit 3 * (dy + 1) + (dx + 1) is cell
  // (x + dx, y + dy) blocked.
  void ExpandByMoves(int x, int y, double g) {
    const unsigned block = Three(y - 1, x) | (Three(y, x) << 3) | (Three(y + 1, x) << 6);
    auto blocked = [block](int dx, int dy) { return (block >> (3 * (dy + 1) + dx + 1)) & 1u; };
    for (int d = 0; d < 8; ++d) {
      const int dx = kDx[d];
      const int dy = kDy[d];
      if (blocked(dx, dy) || (IsDiagonal(d) && (blocked(dx, 0) || blocked(0, dy)))) continue;
      const int jx = x + dx;
      const int jy = y + dy;
      const int j = jy * width_ + jx;
      Node& n = state_->Touch(j);
      if (n.key & kClosed) continue;
      const double factor = kWeighted ? static_cast<double>(factors_[j]) : 1.0;
      const double new_g = g + (IsDiagonal(d) ? kSqrt2 : 1.0) * factor;
      if (new_g < n.g) {
        state_->SetParent(n, new_g, d);
        state_->open().Push(new_g + Heuristic(jx, jy), new_g, j, jy);
      }
    }
  }

  // Pushes the successors of (x, y), pruned by the move that entered it.
  void Expand(int x, int y, double g, int direction) {
    // A blocked start (the robot stands there anyway) breaks the pruning
    // rules around it, which assume it free; they still hold past its
    // neighbours, as no shortest path comes back next to the start.
    if (NearCost(x, y) || (direction == static_cast<int>(kNoParent) && Blocked(x, y))) {
      ExpandByMoves(x, y, g);
      return;
    }
    if (direction == static_cast<int>(kNoParent)) {
      for (int d = 0; d < 8; ++d) Add(x, y, g, kDx[d], kDy[d]);
      return;
    }
    const int dx = kDx[direction];
    const int dy = kDy[direction];
    if (IsDiagonal(direction)) {
      Add(x, y, g, dx, 0);
      Add(x, y, g, 0, dy);
      Add(x, y, g, dx, dy);
      return;
    }
    Add(x, y, g, dx, dy);
    // A free side cell whose cell behind is blocked could not be reached
    // more cheaply without passing here: it and the diagonal past it are
    // forced.
    for (int side = -1; side <= 1; side += 2) {
      const int px = dy == 0 ? 0 : side;
      const int py = dy == 0 ? side : 0;
      if (!Blocked(x + px, y + py) && Blocked(x - dx + px, y - dy + py)) {
        Add(x, y, g, px, py);
        Add(x, y, g, dx + px, dy + py);
      }
    }
  }

  // Scans straight from (x, y) now. A diagonal scan, which runs a straight
  // scan per cell, waits until nothing on the open list comes before its
  // first cell, so in open space the scans away from the goal rarely run.
  void Add(int x, int y, double g, int dx, int dy) {
    const bool diagonal = dx != 0 && dy != 0;
    if (!diagonal) {
      Jump(x, y, g, dx, dy);
      return;
    }
    if (Blocked(x + dx, y + dy) || Blocked(x + dx, y) || Blocked(x, y + dy)) return;
    const double first_g = g + kSqrt2;
    const double first_f = first_g + Heuristic(x + dx, y + dy);
    const int ray = (DirectionOf(dx, dy) + 1) << kRayShift;
    state_->open().Push(first_f, first_g, y * width_ + x, y | ray);
  }

  // Scans from (x, y) in (dx, dy) and pushes the jump point it finds.
  void Jump(int x, int y, double g, int dx, int dy) {
    const bool diagonal = dx != 0 && dy != 0;
    const int k = diagonal ? JumpDiagonal(x, y, dx, dy) : JumpStraight(x, y, dx, dy);
    if (k == 0) return;
    const int jx = x + k * dx;
    const int jy = y + k * dy;
    const int j = jy * width_ + jx;
    Node& n = state_->Touch(j);
    if (n.key & kClosed) return;
    // Formed as TracePath forms it, so the parent is found again exactly.
    const double new_g = g + k * (diagonal ? kSqrt2 : 1.0);
    if (new_g < n.g) {
      state_->SetParent(n, new_g, DirectionOf(dx, dy));
      state_->open().Push(new_g + Heuristic(jx, jy), new_g, j, jy);
    }
  }

  // Steps from (x, y) to the next jump point along a row or column; 0 when
  // the scan runs into a blocked cell first. A column is scanned as a row of
  // the transposed grid.
  int JumpStraight(int x, int y, int dx, int dy) const {
    const bool row = dy == 0;
    const BitLines& lines = row ? rows_ : cols_;
    const int line = row ? y : x;
    const int at = row ? x : y;
    const int step = row ? dx : dy;
    bool forced = false;
    const int p = step > 0 ? lines.ScanForward(line, at + 1, &forced, row ? near_rows_ : near_cols_)
                           : lines.ScanBackward(line, at - 1, &forced, row ? near_rows_ : near_cols_);
    const int goal_at = row ? goal_.x : goal_.y;
    const int to_goal = (goal_at - at) * step;
    if ((row ? goal_.y : goal_.x) == line && to_goal > 0 && (p - goal_at) * step >= 0) return to_goal;
    return forced ? (p - at) * step : 0;
  }

  // Steps diagonally until the goal or a cell whose straight scans find a
  // jump point; 0 when a diagonal move is not allowed first.
  int JumpDiagonal(int x, int y, int dx, int dy) const {
    for (int k = 1;; ++k) {
      if (Blocked(x + dx, y) || Blocked(x, y + dy) || Blocked(x + dx, y + dy)) return 0;
      x += dx;
      y += dy;
      if ((x == goal_.x && y == goal_.y) || NearCost(x, y) || JumpStraight(x, y, dx, 0) != 0 ||
          JumpStraight(x, y, 0, dy) != 0)
        return k;
    }
  }

  const BitLines& rows_;
  const BitLines& cols_;
  const BitLines* near_rows_;  // null without a cost layer
  const BitLines* near_cols_;
  const float* factors_;
  const double heuristic_scale_;
  const int width_;
  const Cell goal_;
  SearchState* state_;
};

template <Heuristic kHeuristic>
int RunSearch(const BlockedBits& bits, const JumpCosts* costs, Cell start, Cell goal, SearchState* state,
              int* expanded, double max_f) {
  if (costs != nullptr) return JumpSearch<kHeuristic, true>(bits, costs, goal, state).Run(start, max_f, expanded);
  return JumpSearch<kHeuristic, false>(bits, costs, goal, state).Run(start, max_f, expanded);
}

}  // namespace

int JumpPointSearch(const BlockedBits& bits, const JumpCosts* costs, Heuristic heuristic, Cell start,
                    Cell goal, SearchState* state, int* expanded, double max_f) {
  assert(!bits.rows().Blocked(goal.y, goal.x));
  assert(bits.rows().count() <= kRowMask);
  if (heuristic == Heuristic::kOctile)
    return RunSearch<Heuristic::kOctile>(bits, costs, start, goal, state, expanded, max_f);
  return RunSearch<Heuristic::kEuclidean>(bits, costs, start, goal, state, expanded, max_f);
}

}  // namespace dynav
