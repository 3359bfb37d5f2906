#include "plan/search_state.h"

#include <algorithm>

namespace dynav {

void SearchState::BeginQuery(int size) {
  if (nodes_.size() != static_cast<size_t>(size)) nodes_.assign(size, Node{0.0, 0});
  if (++stamp_ >= kStampLimit || stamp_ == 0) {
    for (Node& n : nodes_) n.key = 0;
    stamp_ = 1;
  }
  open_.Clear();
}

void SearchState::TracePath(int width, int end, bool jumps, const float* factors,
                            std::vector<Cell>* cells, double* length) const {
  int straight = 0;
  int diagonal = 0;
  int index = end;
  // Without factors every move costs at least 1, so g bounds the cells: one
  // allocation instead of a push_back regrowth per tick (A's whole path).
  if (factors == nullptr) cells->reserve(cells->size() + static_cast<size_t>(nodes_[end].g) + 2);
  for (;;) {
    cells->push_back(Cell{index % width, index / width});
    const int direction = nodes_[index].key & kDirectionMask;
    if (direction == kNoParent) break;
    const int back = kDx[direction] + kDy[direction] * width;
    const double step = IsDiagonal(direction) ? kSqrt2 : 1.0;
    const double g = nodes_[index].g;
    int steps = 1;
    int parent = index - back;
    // The same products as the search formed, so equality is exact.
    auto segment = [&] {
      return steps == 1 && factors != nullptr ? step * static_cast<double>(factors[index]) : steps * step;
    };
    while (jumps && !(Seen(parent) && (nodes_[parent].key & kClosed) && nodes_[parent].g + segment() == g)) {
      cells->push_back(Cell{parent % width, parent / width});
      parent -= back;
      ++steps;
    }
    (IsDiagonal(direction) ? diagonal : straight) += steps;
    index = parent;
  }
  std::reverse(cells->begin(), cells->end());
  *length = straight + diagonal * kSqrt2;
}

}  // namespace dynav
