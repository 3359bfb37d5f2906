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
};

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
  int end = -1;
  bool jumps = false;
  // A blocked goal only matters for partial paths, which jump point search
  // does not produce: plain A* finds them.
  if (options.allow_jump_points && !grid.IsBlocked(q.goal)) {
    impl_->bits.Build(grid);
    JumpCosts costs;
    if (weighted) {
      impl_->near.Mark(cost->touched(), grid.width(), grid.height());
      costs = JumpCosts{&impl_->near, q.factors, q.heuristic_scale};
    }
    state.BeginQuery(grid.size());
    end = JumpPointSearch(impl_->bits, weighted ? &costs : nullptr, options.heuristic, start, goal, &state,
                          &result.expanded);
    jumps = end >= 0;
    if (end < 0 && !q.partial) return result;
  }
  if (end < 0) {
    int expanded = 0;
    state.BeginQuery(grid.size());
    end = weighted ? impl_->Dispatch<true>(options.heuristic, q, &expanded)
                   : impl_->Dispatch<false>(options.heuristic, q, &expanded);
    result.expanded += expanded;
    if (end < 0) return result;
  }
  result.status = end == q.goal ? SearchStatus::kFound : SearchStatus::kPartial;
  result.cost = state.node(end).g;
  state.TracePath(grid.width(), end, jumps, q.factors, &result.cells, &result.length);
  return result;
}

}  // namespace dynav
