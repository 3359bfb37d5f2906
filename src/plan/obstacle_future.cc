#include "dynav/obstacle_future.h"

#include <cassert>
#include <limits>

namespace dynav {

int ObstacleFuture::ticks() const {
  if (radii.empty()) return std::numeric_limits<int>::max();
  const int boundaries = static_cast<int>(positions.size() / radii.size());
  return boundaries == 0 ? 0 : (first_boundary + boundaries - 1) / substeps;
}

void ObstacleFuture::AddBoundary(const std::vector<Vec2>& centres) {
  assert(centres.size() == radii.size());
  positions.insert(positions.end(), centres.begin(), centres.end());
}

void ObstacleFuture::DropBefore(int boundary) {
  assert(boundary >= first_boundary);
  const size_t drop = static_cast<size_t>(boundary - first_boundary) * radii.size();
  assert(drop <= positions.size());
  positions.erase(positions.begin(), positions.begin() + static_cast<std::ptrdiff_t>(drop));
  first_boundary = boundary;
}

}  // namespace dynav
