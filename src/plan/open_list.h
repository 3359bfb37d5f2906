// The A* open list: a binary min-heap on f with lazy deletion (a cell may be
// pushed again when its g improves; the caller skips entries of closed cells).
#pragma once

#include <cstdint>
#include <vector>

namespace dynav {

struct OpenEntry {
  double f;
  double g;
  std::int32_t index;
  std::int32_t y;  // the cell's row, carried along to spare a division
};

class OpenList {
 public:
  void Clear() { heap_.clear(); }
  bool empty() const { return heap_.empty(); }
  size_t size() const { return heap_.size(); }

  void Push(double f, double g, std::int32_t index, std::int32_t y) {
    heap_.push_back(OpenEntry{f, g, index, y});
    SiftUp(heap_.size() - 1);
  }

  OpenEntry Pop() {
    const OpenEntry top = heap_.front();
    const OpenEntry last = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) SiftDown(last);
    return top;
  }

 private:
  // Smaller f first; among equal f, larger g first (the entry nearer the goal),
  // which keeps A* from expanding whole plateaus of equal f.
  static bool Before(const OpenEntry& a, const OpenEntry& b) {
    // Bitwise, not short-circuit: no branch for the heap's child choice.
    return (a.f < b.f) | ((a.f == b.f) & (a.g > b.g));
  }

  void SiftUp(size_t at) {
    const OpenEntry moving = heap_[at];
    while (at > 0) {
      const size_t parent = (at - 1) / 2;
      if (!Before(moving, heap_[parent])) break;
      heap_[at] = heap_[parent];
      at = parent;
    }
    heap_[at] = moving;
  }

  // Places moving into the hole left at the root, as the textbook sift-down
  // would, with fewer unpredictable branches: the hole first sinks to a leaf
  // along the smaller children, then moving rises back up that path past
  // every entry that does not come strictly before it. The path is sorted, so
  // that is the slot the textbook loop stops at, ties included.
  void SiftDown(const OpenEntry& moving) {
    const size_t n = heap_.size();
    size_t at = 0;
    for (size_t child = 1; child < n; child = 2 * at + 1) {
      if (child + 1 < n) child += Before(heap_[child + 1], heap_[child]);
      heap_[at] = heap_[child];
      at = child;
    }
    while (at > 0) {
      const size_t parent = (at - 1) / 2;
      if (Before(heap_[parent], moving)) break;
      heap_[at] = heap_[parent];
      at = parent;
    }
    heap_[at] = moving;
  }

  std::vector<OpenEntry> heap_;
};

}  // namespace dynav
