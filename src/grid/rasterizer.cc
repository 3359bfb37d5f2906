#include "grid/rasterizer.h"

#include <algorithm>
#include <cmath>

namespace dynav {

void RasterizeObstacles(const std::vector<SensedObstacle>& obstacles, double extra_radius,
                        PlanningGrid* grid) {
  for (const SensedObstacle& o : obstacles) {
    const double reach = o.radius + extra_radius;
    const double reach2 = reach * reach;
    // Cells whose centre (i + 0.5) can lie within reach of the centre.
    const int x0 = std::max(0, static_cast<int>(std::ceil(o.position.x() - reach - 0.5)));
    const int x1 = std::min(grid->width() - 1, static_cast<int>(std::floor(o.position.x() + reach - 0.5)));
    const int y0 = std::max(0, static_cast<int>(std::ceil(o.position.y() - reach - 0.5)));
    const int y1 = std::min(grid->height() - 1, static_cast<int>(std::floor(o.position.y() + reach - 0.5)));
    for (int y = y0; y <= y1; ++y) {
      const double dy = y + 0.5 - o.position.y();
      for (int x = x0; x <= x1; ++x) {
        const double dx = x + 0.5 - o.position.x();
        if (dx * dx + dy * dy >= reach2) continue;
        grid->MarkObstacle(y * grid->width() + x);
      }
    }
  }
}

}  // namespace dynav
