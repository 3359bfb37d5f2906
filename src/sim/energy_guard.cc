#include "sim/energy_guard.h"

#include <cstdio>
#include <stdexcept>

namespace dynav {

void FailObstacleEnergy(double initial, double now, const std::string& where) {
  char change[64];
  std::snprintf(change, sizeof change, "%+.3g %%", 100.0 * (now - initial) / initial);
  throw std::runtime_error(where + ": the obstacles' kinetic energy changed by " + change +
                           " since the run began, beyond the 1 % the physics is trusted to; Box2D "
                           "resolves a disk struck while touching a wall or another disk only "
                           "approximately: lower the obstacle speeds or count (docs/MODEL.md, \"Speed\")");
}

}  // namespace dynav
