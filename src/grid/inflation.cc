#include "grid/inflation.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace dynav {
namespace {

// Whether the disk of radius r on the centre of cell c overlaps the box of
// cell s: the centre's distance to the box is below r.
bool CentreDiskOverlapsCell(Cell c, Cell s, double r) {
  const double dx = std::max(0.0, std::abs(c.x - s.x) - 0.5);
  const double dy = std::max(0.0, std::abs(c.y - s.y) - 0.5);
  return dx * dx + dy * dy < r * r;
}

void Inflate(PlanningGrid* grid, Cell c) {
  if (grid->At(c) == CellState::kFree) grid->Set(c, CellState::kInflated);
}

}  // namespace

void InflateStatic(double robot_radius, PlanningGrid* grid) {
  const double r = robot_radius;
  const int w = grid->width(), h = grid->height();
  // The border: a centre i + 0.5 closer than r to x = 0 or x = w.
  // Only the band of ceil(r) cells along the border can qualify.
  const int band = static_cast<int>(std::ceil(r));
  const auto near_border = [&](int x, int y) {
    return x + 0.5 < r || w - x - 0.5 < r || y + 0.5 < r || h - y - 0.5 < r;
  };
  for (int y = 0; y < h; ++y) {
    const bool whole_row = y < band || y >= h - band;
    for (int x = 0; x < w; x = (whole_row || x + 1 < band || x + 1 >= w - band) ? x + 1 : w - band)
      if (near_border(x, y)) Inflate(grid, Cell{x, y});
  }
  // Static cells: every cell within reach of one (collected first, so the
  // cells marked here are not taken for static ones).
  // memchr over the bytes finds them in the same row-major order as a cell
  // by cell loop, at a fraction of its cost (every run does this).
  std::vector<Cell> statics;
  const auto* bytes = reinterpret_cast<const unsigned char*>(grid->data());
  const size_t count = static_cast<size_t>(grid->size());
  const auto kStaticByte = static_cast<unsigned char>(CellState::kStatic);
  for (size_t i = 0; i < count; ++i) {
    const void* found = std::memchr(bytes + i, kStaticByte, count - i);
    if (found == nullptr) break;
    i = static_cast<size_t>(static_cast<const unsigned char*>(found) - bytes);
    statics.push_back(grid->CellOf(static_cast<int>(i)));
  }
  const int reach = static_cast<int>(std::ceil(r + 0.5));
  for (const Cell s : statics) {
    for (int y = std::max(0, s.y - reach); y <= std::min(h - 1, s.y + reach); ++y)
      for (int x = std::max(0, s.x - reach); x <= std::min(w - 1, s.x + reach); ++x)
        if (CentreDiskOverlapsCell(Cell{x, y}, s, r)) Inflate(grid, Cell{x, y});
  }
}

}  // namespace dynav
