#include "bindings.h"

#include <algorithm>

#include "dynav/batch.h"

namespace dynav_python {

using dynav::RunRecord;

py::dict RecordDict(const RunRecord& r) {
  py::dict d;
  d["world"] = r.world;
  d["planner"] = r.planner;
  d["run"] = r.run;
  d["seed"] = r.seed;
  d["outcome"] = dynav::OutcomeName(r.outcome);
  d["crashed"] = r.crashed;
  d["iterations"] = r.iterations;
  d["moves"] = r.moves;
  d["ticks"] = r.ticks;
  d["distance"] = r.distance;
  d["min_clearance"] = r.min_clearance;
  d["crash_time"] = r.crash_time;
  // The planner's own counters, each a runs.csv column (RunRecord::counters).
  for (const auto& [name, value] : r.counters) d[py::str(name)] = value;
  // A continuous robot's motion columns (only its worlds' runs.csv has them).
  if (r.has_motion) {
    d["mean_abs_jerk"] = r.mean_abs_jerk;
    d["angular_effort"] = r.angular_effort;
  }
  if (r.hit == RunRecord::kHitNone)
    d["hit"] = py::none();
  else if (r.hit == RunRecord::kHitStatic)
    d["hit"] = "static";
  else
    d["hit"] = r.hit;
  d["spl"] = r.spl;
  d["ticks_to_goal"] = r.outcome == dynav::Outcome::kReached ? r.ticks : -1;
  d["message"] = r.message;  // why the run ended invalid; "" otherwise
  return d;
}

const dynav::PlannerDef& PlannerNamed(const dynav::WorldDef& world, py::handle name) {
  const std::string text = StrArg(name, "planner");
  if (text.empty()) return world.planners.at(0);
  const auto it = std::find_if(world.planners.begin(), world.planners.end(),
                               [&](const dynav::PlannerDef& p) { return p.name == text; });
  if (it == world.planners.end()) {
    std::string names;
    for (const dynav::PlannerDef& p : world.planners) names += (names.empty() ? "" : ", ") + p.name;
    throw py::value_error("planner '" + text + "' is not a planner of world '" + world.name +
                          "' (it has " + names + ")");
  }
  return *it;
}

}  // namespace dynav_python
