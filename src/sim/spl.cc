#include "dynav/spl.h"

#include <algorithm>
#include <cmath>

#include "plan/space_time_search.h"

namespace dynav {

double FreeShortestDistance(const WorldDef& world) {
  const SpaceTimeSearch search(world);
  const Cell s = world.robot.start;
  return search.CostToGo()[static_cast<size_t>(s.y) * world.arena.width + s.x];
}

double Spl(double shortest, const RunRecord& record) {
  if (record.outcome != Outcome::kReached) return 0.0;
  const double longest = std::max(shortest, record.distance);
  return longest > 0.0 ? shortest / longest : 1.0;
}

}  // namespace dynav
