// The planning grid packed one bit per cell (1 = blocked), by rows and by
// columns, so jump point search scans 64 cells of a line per step.
#pragma once

#include <cstdint>
#include <vector>

#include "dynav/planning_grid.h"

namespace dynav {

// Lines of bits: line i, bit p is cell p of line i. Everything outside the
// lines (line -1 and count, position -1 and past length) reads as blocked.
class BitLines {
 public:
  // Sets every bit, padding included, to fill.
  void Resize(int count, int length, bool fill = true);
  int count() const { return count_; }
  int length() const { return length_; }
  int words() const { return words_; }
  std::uint64_t* Line(int i) { return bits_.data() + (i + 1) * stride_ + 1; }
  const std::uint64_t* Line(int i) const { return bits_.data() + (i + 1) * stride_ + 1; }
  bool Blocked(int line, int p) const { return (Line(line)[p >> 6] >> (p & 63)) & 1; }

  // First position at or after from (toward higher positions) that is
  // blocked, or whose neighbour on an adjacent line is free while the cell
  // behind that neighbour is blocked (a forced neighbour of a move along the
  // line). *forced says which. A set bit of stops, the same line of other
  // lines when given, also counts as forced. ScanBackward is the mirror image.
  int ScanForward(int line, int from, bool* forced, const BitLines* stops = nullptr) const;
  int ScanBackward(int line, int from, bool* forced, const BitLines* stops = nullptr) const;
  void Set(int line, int p) { Line(line)[p >> 6] |= std::uint64_t{1} << (p & 63); }
  void Clear(int line, int p) { Line(line)[p >> 6] &= ~(std::uint64_t{1} << (p & 63)); }

 private:
  int count_ = 0;
  int length_ = 0;
  int words_ = 0;
  int stride_ = 0;
  std::vector<std::uint64_t> bits_;
};

inline int BitLines::ScanForward(int line, int from, bool* forced, const BitLines* stops) const {
  const std::uint64_t* a = Line(line - 1);
  const std::uint64_t* c = Line(line);
  const std::uint64_t* d = Line(line + 1);
  const std::uint64_t* e = stops != nullptr ? stops->Line(line) : nullptr;
  int w = from >> 6;
  std::uint64_t mask = ~std::uint64_t{0} << (from & 63);
  for (;; ++w, mask = ~std::uint64_t{0}) {
    // Bit p of behind_a: cell p - 1 of line - 1 is blocked.
    const std::uint64_t behind_a = (a[w] << 1) | (a[w - 1] >> 63);
    const std::uint64_t behind_d = (d[w] << 1) | (d[w - 1] >> 63);
    const std::uint64_t extra = e != nullptr ? e[w] : 0;
    const std::uint64_t hits = (c[w] | (~a[w] & behind_a) | (~d[w] & behind_d) | extra) & mask;
    if (hits != 0) {
      const int bit = __builtin_ctzll(hits);
      *forced = ((c[w] >> bit) & 1) == 0;
      return w * 64 + bit;
    }
  }
}

inline int BitLines::ScanBackward(int line, int from, bool* forced, const BitLines* stops) const {
  const std::uint64_t* a = Line(line - 1);
  const std::uint64_t* c = Line(line);
  const std::uint64_t* d = Line(line + 1);
  const std::uint64_t* e = stops != nullptr ? stops->Line(line) : nullptr;
  int w = from >> 6;
  std::uint64_t mask = ~std::uint64_t{0} >> (63 - (from & 63));
  for (;; --w, mask = ~std::uint64_t{0}) {
    const std::uint64_t behind_a = (a[w] >> 1) | (a[w + 1] << 63);
    const std::uint64_t behind_d = (d[w] >> 1) | (d[w + 1] << 63);
    const std::uint64_t extra = e != nullptr ? e[w] : 0;
    const std::uint64_t hits = (c[w] | (~a[w] & behind_a) | (~d[w] & behind_d) | extra) & mask;
    if (hits != 0) {
      const int bit = 63 - __builtin_clzll(hits);
      *forced = ((c[w] >> bit) & 1) == 0;
      return w * 64 + bit;
    }
  }
}

// Cells within one move of a cell whose cost factor is not 1, by rows and
// columns: jump point search expands them one move at a time.
class NearCostBits {
 public:
  // Marks around the cells in touched (all of them, whatever their factor)
  // on a width x height grid, clearing the last marks.
  void Mark(const std::vector<int>& touched, int width, int height);
  const BitLines& rows() const { return rows_; }
  const BitLines& cols() const { return cols_; }

 private:
  void Dilate(BitLines* lines);

  BitLines rows_;
  BitLines cols_;
  std::vector<std::uint64_t> previous_;  // a line before dilating across lines
};

// The cells reachable from a start cell of a packed grid, the start counted
// as free. Without corner cutting every diagonal move has a free cell beside
// it, so that is 4-connected reachability: free runs of a row are filled
// from the reached cells, and the rows next to it take what lies above and
// below them, until nothing changes.
class ReachableBits {
 public:
  void Flood(const BitLines& blocked_rows, int start_x, int start_y);
  bool Reached(int x, int y) const { return reached_.Blocked(y, x); }

 private:
  BitLines reached_;      // 1 = reached
  std::vector<int> todo_;  // rows whose reached cells grew
};

class BlockedBits {
 public:
  // Packs grid; rows(): line y is row y, cols(): line x is column x. A grid
  // of the last one's size only updates the rows and bits that changed.
  void Build(const PlanningGrid& grid);
  const BitLines& rows() const { return rows_; }
  const BitLines& cols() const { return cols_; }

 private:
  BitLines rows_;
  BitLines cols_;
  std::vector<CellState> shadow_;       // the cells last packed
  std::vector<std::uint64_t> scratch_;  // one packed row
};

}  // namespace dynav
