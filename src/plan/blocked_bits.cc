#include "plan/blocked_bits.h"

#include <algorithm>
#include <cstring>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

namespace dynav {
namespace {

constexpr std::uint64_t kAll = ~std::uint64_t{0};

// In place: afterwards bit i of a[j] is what bit j of a[i] was. Swaps ever
// smaller off-diagonal blocks; the inner loops run over contiguous rows.
void Transpose64(std::uint64_t a[64]) {
  std::uint64_t mask = 0x00000000FFFFFFFFull;
  for (int j = 32; j != 0; j >>= 1, mask ^= mask << j) {
    for (int k0 = 0; k0 < 64; k0 += 2 * j) {
      for (int k = k0; k < k0 + j; ++k) {
        const std::uint64_t t = ((a[k] >> j) ^ a[k + j]) & mask;
        a[k] ^= t << j;
        a[k + j] ^= t;
      }
    }
  }
}

}  // namespace

void BitLines::Resize(int count, int length, bool fill) {
  count_ = count;
  length_ = length;
  words_ = (length + 63) / 64;
  stride_ = words_ + 2;
  bits_.assign(static_cast<size_t>(count + 2) * stride_, fill ? kAll : 0);
}

namespace {

// Packs the cells of one row into words, 1 = blocked, bits past width set.
void PackRow(const CellState* line, int width, std::uint64_t* row) {
  int x = 0;
#ifdef __SSE2__
  // 16 cells per step; a step never straddles two words. The last step
  // reloads the final 16 cells and keeps the ones not yet packed.
  auto blocked16 = [&](int at) {
    const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(line + at));
    const auto free = _mm_movemask_epi8(_mm_cmpeq_epi8(v, _mm_setzero_si128()));
    return static_cast<std::uint64_t>(~static_cast<std::uint32_t>(free) & 0xFFFFu);
  };
  std::uint64_t word = 0;
  for (; x + 16 <= width; x += 16) {
    word |= blocked16(x) << (x & 63);
    if ((x & 63) == 48) {
      row[x >> 6] = word;
      word = 0;
    }
  }
  if (x < width && width >= 16) {
    word |= (blocked16(width - 16) >> (16 - (width - x))) << (x & 63);
    x = width;
  }
  if (x & 63) row[(x - 1) >> 6] = word;
#endif
  for (; x < width; ++x) {
    if ((x & 63) == 0) row[x >> 6] = 0;
    row[x >> 6] |= static_cast<std::uint64_t>(line[x] != CellState::kFree) << (x & 63);
  }
  if (width & 63) row[width >> 6] |= kAll << (width & 63);
}

}  // namespace

void BlockedBits::Build(const PlanningGrid& grid) {
  const int width = grid.width();
  const int height = grid.height();
  const CellState* cells = grid.cells().data();
  if (rows_.count() == height && rows_.length() == width) {
    // Same size as the last query's grid (usually the last tick's): flip
    // the column bits of the cells that changed, sparing the transpose.
    scratch_.resize(rows_.words());
    for (int y = 0; y < height; ++y) {
      // Rows equal to the last grid's are skipped: comparing bytes is cheaper
      // than packing them (a static map repacks nothing).
      const CellState* line = cells + static_cast<size_t>(y) * width;
      CellState* seen = shadow_.data() + static_cast<size_t>(y) * width;
      if (std::memcmp(line, seen, width) == 0) continue;
      std::memcpy(seen, line, width);
      PackRow(line, width, scratch_.data());
      std::uint64_t* row = rows_.Line(y);
      for (int w = 0; w < rows_.words(); ++w) {
        for (std::uint64_t diff = scratch_[w] ^ row[w]; diff != 0; diff &= diff - 1) {
          const int x = w * 64 + __builtin_ctzll(diff);
          cols_.Line(x)[y >> 6] ^= std::uint64_t{1} << (y & 63);
        }
        row[w] = scratch_[w];
      }
    }
    return;
  }
  rows_.Resize(height, width);
  cols_.Resize(width, height);
  shadow_.assign(grid.cells().begin(), grid.cells().end());
  for (int y = 0; y < height; ++y) PackRow(cells + static_cast<size_t>(y) * width, width, rows_.Line(y));
  // Columns: transpose 64 x 64 blocks of rows.
  std::uint64_t block[64];
  for (int by = 0; by < cols_.words(); ++by) {
    for (int bx = 0; bx < rows_.words(); ++bx) {
      for (int i = 0; i < 64; ++i) {
        const int y = by * 64 + i;
        block[i] = y < height ? rows_.Line(y)[bx] : kAll;
      }
      Transpose64(block);
      for (int j = 0; j < 64 && bx * 64 + j < width; ++j) cols_.Line(bx * 64 + j)[by] = block[j];
    }
  }
}

}  // namespace dynav

namespace dynav {

void NearCostBits::Mark(const std::vector<int>& touched, int width, int height) {
  rows_.Resize(height, width, false);
  cols_.Resize(width, height, false);
  for (const int index : touched) {
    const int x = index % width;
    const int y = index / width;
    rows_.Set(y, x);
    cols_.Set(x, y);
  }
  Dilate(&rows_);
  Dilate(&cols_);
}

// Grows the set bits of every line by one position and one line each way;
// the padding stays clear. Along a line first, in place, then across lines
// from a copy of the line before.
void NearCostBits::Dilate(BitLines* lines) {
  const int words = lines->words();
  const int length = lines->length();
  const std::uint64_t last_mask = (length & 63) ? ~(~std::uint64_t{0} << (length & 63)) : ~std::uint64_t{0};
  for (int line = 0; line < lines->count(); ++line) {
    std::uint64_t* bits = lines->Line(line);
    std::uint64_t before = 0;  // the word before, as it was
    for (int w = 0; w < words; ++w) {
      const std::uint64_t word = bits[w];
      const std::uint64_t after = w + 1 < words ? bits[w + 1] : 0;
      bits[w] = word | (word << 1) | (word >> 1) | (before >> 63) | (after << 63);
      before = word;
    }
    bits[words - 1] &= last_mask;
  }
  previous_.assign(words, 0);
  for (int line = 0; line < lines->count(); ++line) {
    std::uint64_t* bits = lines->Line(line);
    const std::uint64_t* next = line + 1 < lines->count() ? lines->Line(line + 1) : nullptr;
    for (int w = 0; w < words; ++w) {
      const std::uint64_t word = bits[w];
      bits[w] = word | previous_[w] | (next != nullptr ? next[w] : 0);
      previous_[w] = word;
    }
  }
}

}  // namespace dynav

namespace dynav {
namespace {

// Grows the set bits of seeds (within free) through runs of free bits
// toward bit 63, or toward bit 0 (Kogge-Stone fill).
std::uint64_t FillUp(std::uint64_t seeds, std::uint64_t free) {
  for (int shift = 1; shift < 64; shift *= 2) {
    seeds |= free & (seeds << shift);
    free &= free << shift;
  }
  return seeds;
}
std::uint64_t FillDown(std::uint64_t seeds, std::uint64_t free) {
  for (int shift = 1; shift < 64; shift *= 2) {
    seeds |= free & (seeds >> shift);
    free &= free >> shift;
  }
  return seeds;
}

}  // namespace

void ReachableBits::Flood(const BitLines& blocked_rows, int start_x, int start_y) {
  const int height = blocked_rows.count();
  const int words = blocked_rows.words();
  reached_.Resize(height, blocked_rows.length(), false);
  auto free = [&](int y, int w) {
    std::uint64_t f = ~blocked_rows.Line(y)[w];
    if (y == start_y && w == start_x >> 6) f |= std::uint64_t{1} << (start_x & 63);
    return f;
  };
  reached_.Set(start_y, start_x);
  todo_.assign(1, start_y);
  while (!todo_.empty()) {
    const int y = todo_.back();
    todo_.pop_back();
    std::uint64_t* row = reached_.Line(y);
    // Along the row, carrying across word boundaries both ways.
    std::uint64_t carry = 0;
    for (int w = 0; w < words; ++w) {
      const std::uint64_t f = free(y, w);
      row[w] = FillUp(row[w] | (carry & f & 1), f);
      carry = row[w] >> 63;
    }
    carry = 0;
    for (int w = words - 1; w >= 0; --w) {
      const std::uint64_t f = free(y, w);
      row[w] = FillDown(row[w] | ((carry << 63) & f), f);
      carry = row[w] & 1;
    }
    for (int ny = y - 1; ny <= y + 1; ny += 2) {
      if (ny < 0 || ny >= height) continue;
      std::uint64_t* next = reached_.Line(ny);
      bool grew = false;
      for (int w = 0; w < words; ++w) {
        const std::uint64_t added = row[w] & free(ny, w) & ~next[w];
        next[w] |= added;
        grew |= added != 0;
      }
      if (grew) todo_.push_back(ny);
    }
  }
}

}  // namespace dynav
