#include "sim/energy_guard.h"

#include "base/number_format.h"

namespace dynav {

void FailObstacleEnergy(double initial, double now, const std::string& where) {
  const double percent = 100.0 * (now - initial) / initial;
  const std::string change = (percent >= 0 ? "+" : "") + FormatSignificant(percent, 3) + " %";
  throw EnergyGuardFailure(where + ": the obstacles' kinetic energy changed by " + change +
                           " since the run began, beyond the 0.1 % the physics guarantees; the "
                           "run is left out of the results (docs/MODEL.md, \"Energy\")");
}

}  // namespace dynav
