// The cells of `dynav sweep`: each --vary KEY=VALUES is one axis, several
// make a grid.
#pragma once

#include <string>
#include <vector>

#include "dynav/world_loader.h"

namespace dynav::cli {

// One --vary: a dotted world key and its values as YAML scalars.
struct SweepAxis {
  std::string key;
  std::vector<std::string> values;
};

// Reads "KEY=V1,V2,..." or "KEY=FROM:TO:STEP" (FROM, FROM + STEP, ... up to
// TO inclusive, written as %.10g so 0.5:3:0.5 gives 0.5,1,...,3). Bad syntax,
// an empty or repeated value, or a range with STEP <= 0 or TO < FROM throws
// InputError naming --vary.
SweepAxis ParseSweepAxis(const std::string& text);

// One cell of the grid: one value per axis, in axis order.
struct SweepCell {
  std::vector<std::string> values;
  std::vector<WorldOverride> overrides;  // key=value of each axis, origin "--vary"
  std::string folder;                    // "obstacles.count=5" or "a=1_b=2", unique per cell
};

// Every combination, the last axis varying fastest. A key given twice and
// grids of more than kMaxSweepCells cells throw InputError.
constexpr size_t kMaxSweepCells = 10000;
std::vector<SweepCell> SweepCells(const std::vector<SweepAxis>& axes);

}  // namespace dynav::cli
