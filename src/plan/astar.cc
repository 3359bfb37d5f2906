#include "dynav/astar.h"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>
#include <utility>

#include "dynav/cost_layer.h"
#include "plan/astar_testing.h"
#include "plan/blocked_bits.h"
#include "plan/heuristic.h"
#include "plan/jump_point_search.h"
#include "plan/search_state.h"

namespace dynav {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The node, the byte of the last grid seen and 4 bits of packed grid and marks.
static_assert(sizeof(Node) + 2 <= AstarSearch::kBytesPerCell, "per-cell state over budget");

std::atomic<std::uint32_t> first_query_stamp{0};

// One query's inputs, flattened for the inner loop.
struct Query {
  int width;
  int height;
  const CellState* cells;
  int start;
  int goal;
  int goal_x;
  int goal_y;
  double heuristic_scale;  // min cost factor, so the heuristic stays admissible
  const float* factors;    // null: every factor is 1
  bool partial;
};

}  // namespace

namespace {

// The buffers of a search, reusable by the next search.
struct SearchMemory {
  SearchState state{first_query_stamp.load()};
  BlockedBits bits;
  NearCostBits near;
  ReachableBits reachable;
  std::vector<int> candidates;
};

// Into *out, the cells of a width x height grid nearest goal (squared
// distance) among those take(x, y) accepts, in a fixed order: squares of
// growing Chebyshev radius, each row by row. Empty when none is.
template <typename Take>
void NearestCells(int width, int height, Cell goal, Take take, std::vector<int>* out) {
  out->clear();
  std::int64_t best = std::numeric_limits<std::int64_t>::max();
  const int max_r = std::max(std::max(goal.x, width - 1 - goal.x), std::max(goal.y, height - 1 - goal.y));
  for (int r = 0; r <= max_r && std::int64_t{r} * r <= best; ++r) {
    for (int y = std::max(goal.y - r, 0); y <= std::min(goal.y + r, height - 1); ++y) {
      const int dy = y - goal.y;
      // The whole row on the square's top and bottom, its two ends elsewhere.
      const int step = dy == r || dy == -r ? 1 : 2 * r;
      for (int x = goal.x - r; x <= goal.x + r; x += step) {
        if (x < 0 || x >= width || !take(x, y)) continue;
        const std::int64_t d2 = std::int64_t{x - goal.x} * (x - goal.x) + std::int64_t{dy} * dy;
        if (d2 < best) {
          best = d2;
          out->clear();
        }
        if (d2 == best) out->push_back(y * width + x);
      }
    }
  }
}

// The memory of the last AstarSearch destroyed on this thread, for the next
// one: a batch creates a planner per run, and giving its memory back to the
// system and faulting it in again costs more than a short run's planning.
thread_local std::optional<SearchMemory> spare_memory;

}  // namespace

void SetFirstQueryStampForTesting(std::uint32_t stamp) {
  first_query_stamp = stamp;
  spare_memory.reset();  // so the next search starts from stamp
}

struct AstarSearch::Impl : SearchMemory {
  explicit Impl(SearchMemory memory) : SearchMemory(std::move(memory)) {}

  // Runs the search; returns the cell the path ends at (the goal, the nearest
  // expanded cell for a partial path) or -1.
  template <Heuristic kHeuristic, bool kWeighted>
  int Search(const Query& q, int* expanded) {
    const int w = q.width;
    auto heuristic = [&](int x, int y) {
      return q.heuristic_scale * BaseHeuristic<kHeuristic>(q.goal_x - x, q.goal_y - y);
    };
    auto is_free = [&](int index) { return q.cells[index] == CellState::kFree || index == q.start; };

    OpenList& open = state.open();
    state.SetStart(q.start);
    open.Push(heuristic(q.start % w, q.start / w), 0.0, q.start, q.start / w);

    int nearest = -1;
    std::int64_t nearest_d2 = std::numeric_limits<std::int64_t>::max();
    double nearest_g = kInfinity;
    int count = 0;
    while (!open.empty()) {
      const OpenEntry entry = open.Pop();
      Node& node = state.node(entry.index);
      if (node.key & kClosed) continue;  // a stale duplicate
      node.key |= kClosed;
      ++count;
      if (entry.index == q.goal) {
        *expanded = count;
        return q.goal;
      }
      const int y = entry.y;
      const int x = entry.index - y * w;
      const double g = node.g;
      if (q.partial) {
        const std::int64_t dx = q.goal_x - x, dy = q.goal_y - y;
        const std::int64_t d2 = dx * dx + dy * dy;
        if (d2 < nearest_d2 || (d2 == nearest_d2 && g < nearest_g)) {
          nearest = entry.index;
          nearest_d2 = d2;
          nearest_g = g;
        }
      }

      auto relax = [&](int direction, double step) {
        const int nx = x + kDx[direction];
        const int ny = y + kDy[direction];
        const int next = entry.index + kDx[direction] + kDy[direction] * w;
        Node& n = state.Touch(next);
        if (n.key & kClosed) return;
        double new_g;
        if constexpr (kWeighted) {
          new_g = g + step * static_cast<double>(q.factors[next]);
        } else {
          new_g = g + step;
        }
        if (new_g < n.g) {
          state.SetParent(n, new_g, direction);
          open.Push(new_g + heuristic(nx, ny), new_g, next, ny);
        }
      };
      const bool east = x + 1 < w && is_free(entry.index + 1);
      const bool west = x > 0 && is_free(entry.index - 1);
      const bool north = y + 1 < q.height && is_free(entry.index + w);
      const bool south = y > 0 && is_free(entry.index - w);
      if (east) relax(0, 1.0);
      if (west) relax(1, 1.0);
      if (north) relax(2, 1.0);
      if (south) relax(3, 1.0);
      // No corner cutting: a diagonal needs both orthogonal neighbours free.
      if (north && east && is_free(entry.index + w + 1)) relax(4, kSqrt2);
      if (north && west && is_free(entry.index + w - 1)) relax(5, kSqrt2);
      if (south && east && is_free(entry.index - w + 1)) relax(6, kSqrt2);
      if (south && west && is_free(entry.index - w - 1)) relax(7, kSqrt2);
    }
    *expanded = count;
    return nearest;
  }

  // The partial path when the goal is blocked or cut off: to the reachable
  // cell nearest the goal, ties to the smaller g, then to the first in
  // NearestCells' order (plain A* keeps the first expanded). Found by jump
  // point search to the nearest cells: first
  // to the nearest free cells, when the goal is blocked; if the first of
  // them cannot be reached, to the nearest cells of the start's component.
  // A cell at the smallest distance that is cut off or dearer than the
  // best one so far costs a search bounded by that best g.
  void PartialByJumps(const PlanningGrid& grid, const Query& q, Heuristic heuristic, const JumpCosts* costs,
                      PathResult* result) {
    const int w = q.width;
    const Cell goal{q.goal_x, q.goal_y};
    bool flooded = false;
    if (!grid.IsBlocked(q.goal)) {
      reachable.Flood(bits.rows(), q.start % w, q.start / w);
      flooded = true;
    }
    for (;;) {
      if (flooded) {
        NearestCells(w, q.height, goal, [&](int x, int y) { return reachable.Reached(x, y); }, &candidates);
      } else {
        NearestCells(w, q.height, goal,
                     [&](int x, int y) { return y * w + x == q.start || !bits.rows().Blocked(y, x); },
                     &candidates);
      }
      int best = -1;
      double best_g = kInfinity;
      for (const int c : candidates) {
        if (c == q.start) {
          // g 0, and plain A* expands the start first.
          result->cells.assign(1, grid.CellOf(c));
          result->length = 0.0;
          best = c;
          best_g = 0.0;
          break;
        }
        state.BeginQuery(grid.size());
        int expanded = 0;
        // Slack for rounding: a cell as cheap as the best one does not win.
        const int end = JumpPointSearch(bits, costs, heuristic, grid.CellOf(q.start), grid.CellOf(c), &state,
                                        &expanded, best_g + 1e-9);
        result->expanded += expanded;
        if (end < 0) {
          if (best < 0 && !flooded) break;  // cut off: search the start's component
          continue;
        }
        if (state.node(end).g >= best_g) continue;
        best = end;
        best_g = state.node(end).g;
        result->cells.clear();
        state.TracePath(w, end, true, q.factors, &result->cells, &result->length);
      }
      if (best >= 0) {
        result->status = best == q.goal ? SearchStatus::kFound : SearchStatus::kPartial;
        result->cost = best_g;
        return;
      }
      assert(!flooded);  // the start is always reachable
      reachable.Flood(bits.rows(), q.start % w, q.start / w);
      flooded = true;
    }
  }

  template <bool kWeighted>
  int Dispatch(Heuristic heuristic, const Query& q, int* expanded) {
    return heuristic == Heuristic::kOctile ? Search<Heuristic::kOctile, kWeighted>(q, expanded)
                                           : Search<Heuristic::kEuclidean, kWeighted>(q, expanded);
  }
};

AstarSearch::AstarSearch() {
  impl_ = std::make_unique<Impl>(spare_memory ? std::move(*spare_memory) : SearchMemory());
  spare_memory.reset();
}
AstarSearch::~AstarSearch() {
  if (impl_ != nullptr && !spare_memory) spare_memory.emplace(std::move(static_cast<SearchMemory&>(*impl_)));
}
AstarSearch::AstarSearch(AstarSearch&&) noexcept = default;
AstarSearch& AstarSearch::operator=(AstarSearch&&) noexcept = default;

PathResult AstarSearch::Find(const PlanningGrid& grid, Cell start, Cell goal,
                             const SearchOptions& options, const CostLayer* cost) {
  PathResult result;
  if (!grid.Contains(start) || !grid.Contains(goal)) {
    result.status = SearchStatus::kInvalid;
    return result;
  }
  const bool weighted = cost != nullptr && !cost->empty();
  assert(cost == nullptr || cost->factors().size() == static_cast<size_t>(grid.size()));
  assert(!weighted || cost->min_factor() >= 0.0f);

  Query q;
  q.width = grid.width();
  q.height = grid.height();
  q.cells = grid.cells().data();
  q.start = grid.Index(start);
  q.goal = grid.Index(goal);
  q.goal_x = goal.x;
  q.goal_y = goal.y;
  q.heuristic_scale = weighted ? static_cast<double>(cost->min_factor()) : 1.0;
  q.factors = weighted ? cost->factors().data() : nullptr;
  q.partial = options.partial_when_unreachable;
  const bool goal_enterable = !grid.IsBlocked(q.goal) || q.goal == q.start;
  if (!goal_enterable && !q.partial) return result;  // kNoPath without searching

  SearchState& state = impl_->state;
  if (options.allow_jump_points) {
    impl_->bits.Build(grid);
    JumpCosts costs;
    if (weighted) {
      impl_->near.Mark(cost->touched(), grid.width(), grid.height());
      costs = JumpCosts{&impl_->near, q.factors, q.heuristic_scale};
    }
    const JumpCosts* jump_costs = weighted ? &costs : nullptr;
    if (!grid.IsBlocked(q.goal)) {
      state.BeginQuery(grid.size());
      const int end = JumpPointSearch(impl_->bits, jump_costs, options.heuristic, start, goal, &state,
                                      &result.expanded);
      if (end >= 0) {
        result.status = SearchStatus::kFound;
        result.cost = state.node(end).g;
        state.TracePath(grid.width(), end, true, q.factors, &result.cells, &result.length);
        return result;
      }
      if (!q.partial) return result;
    }
    impl_->PartialByJumps(grid, q, options.heuristic, jump_costs, &result);
    return result;
  }
  int expanded = 0;
  state.BeginQuery(grid.size());
  const int end = weighted ? impl_->Dispatch<true>(options.heuristic, q, &expanded)
                           : impl_->Dispatch<false>(options.heuristic, q, &expanded);
  result.expanded += expanded;
  if (end < 0) return result;
  result.status = end == q.goal ? SearchStatus::kFound : SearchStatus::kPartial;
  result.cost = state.node(end).g;
  state.TracePath(grid.width(), end, false, q.factors, &result.cells, &result.length);
  return result;
}

}  // namespace dynav
