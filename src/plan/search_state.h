// Per-cell search state shared by plain A* and jump point search: g, a query
// stamp (so no query clears the whole grid) and the move that entered the cell.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "dynav/geometry.h"
#include "plan/open_list.h"

namespace dynav {

// Moves 0-3 are straight, 4-7 diagonal.
constexpr int kDx[8] = {1, -1, 0, 0, 1, -1, 1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, 1, -1, -1};
constexpr bool IsDiagonal(int direction) { return direction >= 4; }
constexpr int DirectionOf(int dx, int dy) {
  return dy == 0 ? (dx > 0 ? 0 : 1) : dx == 0 ? (dy > 0 ? 2 : 3) : 4 + (dx < 0) + 2 * (dy < 0);
}

constexpr double kSqrt2 = 1.41421356237309504880;

// key = stamp << kStampShift | closed bit | direction of the entering move
// (kNoParent at the start). Packed to 12 bytes: g needs a double to keep
// sums of 1 and sqrt(2) exact enough to compare optimal lengths.
#pragma pack(push, 4)
struct Node {
  double g;
  std::uint32_t key;
};
#pragma pack(pop)

constexpr std::uint32_t kDirectionMask = 0x0F;
constexpr std::uint32_t kNoParent = 0x08;
constexpr std::uint32_t kClosed = 0x10;
constexpr int kStampShift = 5;
constexpr std::uint32_t kStampLimit = std::uint32_t{1} << (32 - kStampShift);

class SearchState {
 public:
  explicit SearchState(std::uint32_t first_stamp) : stamp_(first_stamp) {}

  // Starts a query on a grid of size cells without clearing the nodes: a new
  // stamp invalidates them all, except when the counter wraps.
  void BeginQuery(int size);

  Node& node(int index) { return nodes_[index]; }
  const Node& node(int index) const { return nodes_[index]; }
  bool Seen(int index) const { return (nodes_[index].key >> kStampShift) == stamp_; }

  // The node of index, reset to unseen (g infinite) if this query has not
  // touched it yet.
  Node& Touch(int index) {
    Node& n = nodes_[index];
    if ((n.key >> kStampShift) != stamp_) {
      n.key = stamp_ << kStampShift;
      n.g = std::numeric_limits<double>::infinity();
    }
    return n;
  }

  void SetStart(int index) {
    Node& n = Touch(index);
    n.g = 0.0;
    n.key = (stamp_ << kStampShift) | kNoParent;
  }
  void SetParent(Node& n, double g, int direction) {
    n.g = g;
    n.key = (stamp_ << kStampShift) | static_cast<std::uint32_t>(direction);
  }

  OpenList& open() { return open_; }

  // The cells from the start to end and their geometric length. With
  // jumps, a parent may lie several cells back along the entering move: it is
  // the first expanded cell back there whose g plus the segment gives end's g
  // (a single move costs its cell's factor, when factors is not null).
  void TracePath(int width, int end, bool jumps, const float* factors, std::vector<Cell>* cells,
                 double* length) const;

 private:
  std::vector<Node> nodes_;
  std::uint32_t stamp_;
  OpenList open_;
};

}  // namespace dynav
