// The check that keeps a physics failure from passing silently: a run whose
// obstacles gain or lose more than kEnergyTolerance of their kinetic energy
// stops with an error (docs/MODEL.md, "Speed").
#pragma once

#include <string>

namespace dynav {

// Open arenas stay within 0.1 % over 2000 ticks at the loader's edges;
// Box2D's contact-by-contact solver breaks this where a disk is struck while
// it touches a wall or a third disk (fast crowded arenas, map doors).
inline constexpr double kEnergyTolerance = 0.01;

[[noreturn]] void FailObstacleEnergy(double initial, double now, const std::string& where);

// Throws std::runtime_error naming where() (built only on failure) when now
// differs from initial by more than kEnergyTolerance x initial.
template <typename Where>
void CheckObstacleEnergy(double initial, double now, Where where) {
  if (now - initial > kEnergyTolerance * initial || initial - now > kEnergyTolerance * initial)
    FailObstacleEnergy(initial, now, where());
}

}  // namespace dynav
