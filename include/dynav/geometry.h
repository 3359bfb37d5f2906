// Plain geometry shared by every module: grid cells and 2-D vectors.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>

namespace dynav {

// Points and velocities in arena units (1 unit = 1 grid cell), x right, y up.
using Vec2 = Eigen::Vector2d;

// A grid cell (i, j) covers [i, i+1) x [j, j+1).
struct Cell {
  int x = 0;
  int y = 0;
  friend bool operator==(Cell a, Cell b) { return a.x == b.x && a.y == b.y; }
  friend bool operator!=(Cell a, Cell b) { return !(a == b); }
};

inline Vec2 CellCentre(Cell c) { return Vec2(c.x + 0.5, c.y + 0.5); }

// The cell that contains point p (floor of each coordinate).
inline Cell CellAt(const Vec2& p) {
  return Cell{static_cast<int>(std::floor(p.x())), static_cast<int>(std::floor(p.y()))};
}

// An angle (radians) wrapped into (-pi, pi].
inline double WrapAngle(double a) {
  constexpr double kPi = 3.141592653589793;
  a = std::remainder(a, 2 * kPi);
  return a <= -kPi ? a + 2 * kPi : a;
}

}  // namespace dynav
