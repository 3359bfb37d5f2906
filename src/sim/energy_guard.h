// The check that keeps a physics failure from passing silently: a run whose
// obstacles' kinetic energy ends a tick further than kEnergyTolerance from
// its starting value stops with an EnergyGuardFailure (docs/MODEL.md,
// "Energy").
#pragma once

#include <stdexcept>
#include <string>

namespace dynav {

// PhysicsWorld::Step projects every step back to within 0.01 % of the
// starting energy, so this only fires when the projection could not work
// (e.g. a non-finite velocity): a bug, not a property of the world.
inline constexpr double kEnergyTolerance = 1e-3;

// One run's failure; RunBatch finishes the other runs and reports it.
class EnergyGuardFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

[[noreturn]] void FailObstacleEnergy(double initial, double now, const std::string& where);

// Throws EnergyGuardFailure naming where() (built only on failure) when now
// differs from initial by more than kEnergyTolerance x initial (or is not a
// number).
template <typename Where>
void CheckObstacleEnergy(double initial, double now, Where where) {
  if (!(now - initial <= kEnergyTolerance * initial && initial - now <= kEnergyTolerance * initial))
    FailObstacleEnergy(initial, now, where());
}

// The starting energy a run's guard compares with: initial, or NaN (so the
// first check fails) when the test hook DYNAV_TEST_FAIL_ENERGY_RUN names
// run_index. The hook lets tests reach the failed-run path, which correct
// physics never takes.
double GuardedStartingEnergy(double initial, int run_index);

}  // namespace dynav
