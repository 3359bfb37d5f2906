#include "sim/energy_guard.h"

#include <cstdio>
#include <cstdlib>
#include <limits>

namespace dynav {

void FailObstacleEnergy(double initial, double now, const std::string& where) {
  char change[64];
  std::snprintf(change, sizeof change, "%+.3g %%", 100.0 * (now - initial) / initial);
  throw EnergyGuardFailure(where + ": the obstacles' kinetic energy changed by " + change +
                           " since the run began, beyond the 0.1 % the physics guarantees; the "
                           "run is left out of the results (docs/MODEL.md, \"Energy\")");
}

double GuardedStartingEnergy(double initial, int run_index) {
  const char* run = std::getenv("DYNAV_TEST_FAIL_ENERGY_RUN");
  if (run != nullptr && std::atoi(run) == run_index)
    return std::numeric_limits<double>::quiet_NaN();
  return initial;
}

}  // namespace dynav
