#include "plan/blocked_bits.h"

#include <algorithm>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

namespace dynav {
namespace {

constexpr std::uint64_t kAll = ~std::uint64_t{0};

// Bits of 64 cells from cells[0..n): 1 where blocked; missing cells blocked.
std::uint64_t PackWord(const CellState* cells, int n) {
  std::uint64_t word = 0;
  int b = 0;
#ifdef __SSE2__
  const __m128i zero = _mm_setzero_si128();
  for (; b + 16 <= n; b += 16) {
    const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(cells + b));
    const auto free = static_cast<std::uint32_t>(_mm_movemask_epi8(_mm_cmpeq_epi8(v, zero)));
    word |= static_cast<std::uint64_t>(~free & 0xFFFFu) << b;
  }
#endif
  for (; b < n; ++b) word |= static_cast<std::uint64_t>(cells[b] != CellState::kFree) << b;
  if (n < 64) word |= kAll << n;
  return word;
}

// In place: afterwards bit i of a[j] is what bit j of a[i] was.
void Transpose64(std::uint64_t a[64]) {
  std::uint64_t mask = 0x00000000FFFFFFFFull;
  for (int j = 32; j != 0; j >>= 1, mask ^= mask << j) {
    for (int k = 0; k < 64; k = ((k | j) + 1) & ~j) {
      const std::uint64_t t = ((a[k] >> j) ^ a[k | j]) & mask;
      a[k] ^= t << j;
      a[k | j] ^= t;
    }
  }
}

}  // namespace

void BitLines::Resize(int count, int length) {
  count_ = count;
  length_ = length;
  words_ = (length + 63) / 64;
  stride_ = words_ + 2;
  bits_.assign(static_cast<size_t>(count + 2) * stride_, kAll);
}

int BitLines::ScanForward(int line, int from, bool* forced) const {
  const std::uint64_t* a = Line(line - 1);
  const std::uint64_t* c = Line(line);
  const std::uint64_t* d = Line(line + 1);
  int w = from >> 6;
  std::uint64_t mask = kAll << (from & 63);
  for (;; ++w, mask = kAll) {
    // Bit p of behind_a: cell p - 1 of line - 1 is blocked.
    const std::uint64_t behind_a = (a[w] << 1) | (a[w - 1] >> 63);
    const std::uint64_t behind_d = (d[w] << 1) | (d[w - 1] >> 63);
    const std::uint64_t hits = (c[w] | (~a[w] & behind_a) | (~d[w] & behind_d)) & mask;
    if (hits != 0) {
      const int bit = __builtin_ctzll(hits);
      *forced = ((c[w] >> bit) & 1) == 0;
      return w * 64 + bit;
    }
  }
}

int BitLines::ScanBackward(int line, int from, bool* forced) const {
  const std::uint64_t* a = Line(line - 1);
  const std::uint64_t* c = Line(line);
  const std::uint64_t* d = Line(line + 1);
  int w = from >> 6;
  std::uint64_t mask = kAll >> (63 - (from & 63));
  for (;; --w, mask = kAll) {
    const std::uint64_t behind_a = (a[w] >> 1) | (a[w + 1] << 63);
    const std::uint64_t behind_d = (d[w] >> 1) | (d[w + 1] << 63);
    const std::uint64_t hits = (c[w] | (~a[w] & behind_a) | (~d[w] & behind_d)) & mask;
    if (hits != 0) {
      const int bit = 63 - __builtin_clzll(hits);
      *forced = ((c[w] >> bit) & 1) == 0;
      return w * 64 + bit;
    }
  }
}

void BlockedBits::Build(const PlanningGrid& grid) {
  const int width = grid.width();
  const int height = grid.height();
  if (rows_.count() != height || rows_.length() != width) {
    rows_.Resize(height, width);
    cols_.Resize(width, height);
  }
  const CellState* cells = grid.cells().data();
  for (int y = 0; y < height; ++y) {
    std::uint64_t* row = rows_.Line(y);
    for (int w = 0; w < rows_.words(); ++w) {
      const int x = w * 64;
      row[w] = PackWord(cells + y * width + x, std::min(64, width - x));
    }
  }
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
