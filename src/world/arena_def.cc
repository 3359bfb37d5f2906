// Geometry of the arena's static cells that the loader and obstacle placement share.
#include <algorithm>
#include <cmath>

#include "dynav/world_def.h"

namespace dynav {

bool ArenaDef::DiskOverlapsBlocked(const Vec2& centre, double radius, Cell* cell) const {
  if (blocked.empty()) return false;
  // Only the cells under the disk's bounding box can overlap it.
  const int x0 = std::max(0, static_cast<int>(std::floor(centre.x() - radius)));
  const int x1 = std::min(width - 1, static_cast<int>(std::floor(centre.x() + radius)));
  const int y0 = std::max(0, static_cast<int>(std::floor(centre.y() - radius)));
  const int y1 = std::min(height - 1, static_cast<int>(std::floor(centre.y() + radius)));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      if (!IsBlocked(Cell{x, y})) continue;
      // Nearest point of the cell square to the centre.
      const double nx = std::clamp(centre.x(), double(x), double(x + 1));
      const double ny = std::clamp(centre.y(), double(y), double(y + 1));
      if ((Vec2(nx, ny) - centre).squaredNorm() < radius * radius) {
        if (cell != nullptr) *cell = Cell{x, y};
        return true;
      }
    }
  }
  return false;
}

}  // namespace dynav
