// The two Table I worlds the benchmarks measure: as calibrated (issue 4) and
// with the first parameter values issue 2 defined it with
// (bench/worlds/table1-first-values.yaml), loaded once per process.
#pragma once

#include "dynav/world_def.h"
#include "dynav/world_loader.h"

namespace dynav {

inline const WorldDef& TableOneWorld() {
  static const WorldDef world = LoadWorld(DYNAV_SOURCE_DIR "/worlds/paper/table1-sparse.yaml");
  return world;
}

inline const WorldDef& FirstValuesWorld() {
  static const WorldDef world = LoadWorld(DYNAV_SOURCE_DIR "/bench/worlds/table1-first-values.yaml");
  return world;
}

}  // namespace dynav
