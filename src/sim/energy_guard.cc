#include "sim/energy_guard.h"

#include <cstdlib>
#include <limits>

#include "base/number_format.h"

namespace dynav {

void FailObstacleEnergy(double initial, double now, const std::string& where) {
  const double percent = 100.0 * (now - initial) / initial;
  const std::string change = (percent >= 0 ? "+" : "") + FormatSignificant(percent, 3) + " %";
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
