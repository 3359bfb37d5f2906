#include "dynav/spl.h"

#include <algorithm>
#include <cmath>

#include "dynav/model.h"

namespace dynav {

double FreeShortestDistance(const WorldDef& world) { return Model::Compile(world)->free_shortest_distance(); }

double Spl(double shortest, const RunRecord& record) {
  if (record.outcome != Outcome::kReached) return 0.0;
  const double longest = std::max(shortest, record.distance);
  return longest > 0.0 ? shortest / longest : 1.0;
}

}  // namespace dynav
