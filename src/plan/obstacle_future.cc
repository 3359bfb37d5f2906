#include "plan/obstacle_future.h"

#include <cassert>
#include <limits>

namespace dynav {

int ObstacleFuture::ticks() const {
  if (radii.empty()) return std::numeric_limits<int>::max();
  const int boundaries = static_cast<int>(positions.size() / radii.size());
  return boundaries == 0 ? 0 : (boundaries - 1) / substeps;
}

void ObstacleFuture::AddBoundary(const std::vector<Vec2>& centres) {
  assert(centres.size() == radii.size());
  positions.insert(positions.end(), centres.begin(), centres.end());
}

}  // namespace dynav
