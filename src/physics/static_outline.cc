#include "physics/static_outline.h"

#include <cassert>

namespace dynav {
namespace {

// One unit side of a free cell that faces solid space, directed so that the
// free cell lies on its right.
struct Side {
  GridCorner from;
  GridCorner to;
  bool used = false;
};

bool IsSolid(const ArenaDef& arena, int x, int y) {
  const Cell c{x, y};
  return !arena.Contains(c) || arena.IsBlocked(c);
}

GridCorner Direction(const Side& s) { return {s.to.x - s.from.x, s.to.y - s.from.y}; }

// Sign of the turn from direction a to direction b: > 0 left, < 0 right, 0 straight.
int Turn(GridCorner a, GridCorner b) { return a.x * b.y - a.y * b.x; }

}  // namespace

std::vector<std::vector<GridCorner>> TraceStaticOutlines(const ArenaDef& arena) {
  const int w = arena.width, h = arena.height;
  std::vector<Side> sides;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (IsSolid(arena, x, y)) continue;
      if (IsSolid(arena, x, y - 1)) sides.push_back({{x + 1, y}, {x, y}});
      if (IsSolid(arena, x, y + 1)) sides.push_back({{x, y + 1}, {x + 1, y + 1}});
      if (IsSolid(arena, x - 1, y)) sides.push_back({{x, y}, {x, y + 1}});
      if (IsSolid(arena, x + 1, y)) sides.push_back({{x + 1, y + 1}, {x + 1, y}});
    }
  }
  // Sides leaving each corner: at most two (where solid cells touch diagonally).
  const auto corner_index = [w](GridCorner c) { return static_cast<size_t>(c.y) * (w + 1) + c.x; };
  std::vector<std::vector<int>> leaving(static_cast<size_t>(w + 1) * (h + 1));
  for (size_t i = 0; i < sides.size(); ++i) leaving[corner_index(sides[i].from)].push_back(static_cast<int>(i));

  std::vector<std::vector<GridCorner>> loops;
  for (size_t first = 0; first < sides.size(); ++first) {
    if (sides[first].used) continue;
    std::vector<const Side*> chain;
    for (Side* side = &sides[first]; !side->used;) {
      side->used = true;
      chain.push_back(side);
      // At a diagonal pinch take the left turn: the loop hugs the solid cell
      // on its left, the two sides arriving there pair with different sides
      // leaving, and the loops touch without crossing.
      const std::vector<int>& next = leaving[corner_index(side->to)];
      assert(!next.empty() && "every side of a free cell continues at its end");
      side = &sides[next[0]];
      for (int candidate : next)
        if (Turn(Direction(*chain.back()), Direction(sides[candidate])) > 0) side = &sides[candidate];
    }
    // Keep only the corners where the direction changes.
    std::vector<GridCorner> loop;
    for (size_t i = 0; i < chain.size(); ++i) {
      const Side& in = *chain[(i + chain.size() - 1) % chain.size()];
      const Side& out = *chain[i];
      if (Turn(Direction(in), Direction(out)) != 0) loop.push_back(out.from);
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

}  // namespace dynav
