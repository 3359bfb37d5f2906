// The world's oracle for the reports that compare against it (summary.cc,
// paper_report.cc).
#pragma once

#include "dynav/world_def.h"

namespace dynav::report {

// The first planner of type oracle, or null.
inline const PlannerDef* FindOracle(const WorldDef& world) {
  for (const PlannerDef& p : world.planners)
    if (p.type == "oracle") return &p;
  return nullptr;
}

}  // namespace dynav::report
