// Planner types by name: a world file's `type: astar` finds its registration
// here, whose parameter struct (planner_params.h) reads, checks and writes
// the planner's own keys, and whose factory builds the planner.
//
// A type registers from its own source file; nothing else lists it:
//   const dynav::PlannerRegistrar kRegistrar(
//       dynav::RegistrationOf<GainParams, GainPlanner>("gain-planner"));
// A planner built outside dynav registers from a plugin instead
// (dynav/plugin.h). The registry belongs to the world layer, which reads
// world files; the planners above it register into it.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "dynav/planner_params.h"
#include "dynav/world_def.h"

namespace dynav {

class Planner;  // dynav/planner.h

// Builds the planner of a PlannerDef.
using PlannerFactory = std::function<std::unique_ptr<Planner>(const PlannerDef&)>;

struct PlannerRegistration {
  std::string type;  // the world file's `type:` word
  // The type's parameters at their defaults (NoParams for a type without keys).
  std::function<std::unique_ptr<PlannerParams>()> make_params;
  PlannerFactory create;
  // The per-run counters its planners report (PlanDiagnostics::counters),
  // e.g. "repulsion_ticks": each becomes a column of runs.csv and a mean of
  // the summaries. Names are lower_snake_case.
  std::vector<std::string> counters;
  std::string origin = "built in";  // or the plugin file it came from
};

// The registration of a planner class P constructed from a PlannerDef, whose
// parameters are Params.
template <typename Params, typename P>
PlannerRegistration RegistrationOf(std::string type, std::vector<std::string> counters = {}) {
  PlannerRegistration r;
  r.type = std::move(type);
  r.counters = std::move(counters);
  r.make_params = [] { return std::make_unique<Params>(); };
  r.create = [](const PlannerDef& def) -> std::unique_ptr<Planner> { return std::make_unique<P>(def); };
  return r;
}

// Adds a type; throws std::logic_error when its name is taken, it lacks
// make_params or create, or a counter's name fails IsCounterName.
void RegisterPlanner(PlannerRegistration registration);
// The registration of type, or null.
const PlannerRegistration* FindPlannerType(const std::string& type);
// Every registered type, by name.
std::vector<const PlannerRegistration*> PlannerTypes();

// A copy of def's parameters, or registration's defaults when def has none:
// what the checks and the writer walk.
std::unique_ptr<PlannerParams> ParamsOrDefaults(const PlannerDef& def, const PlannerRegistration& registration);

// Whether name may name a counter: lower_snake_case (a letter first) and
// none of runs.csv's other columns (nor "message", a key of Python's records).
bool IsCounterName(const std::string& name);

// A crowd world's runs.csv column: the ticks in which the robot came closer
// than obstacles.crowd.personal_distance to an agent (docs/MODEL.md, "Crowds").
inline constexpr const char kDiscomfortCounter[] = "discomfort_ticks";

// The counters of the world's planners, each once, by name, and a crowd
// world's kDiscomfortCounter, then a continuous robot's kRunsCsvMotionColumns:
// the columns of its runs.csv between the head and the tail. Types nobody
// registered declare none.
std::vector<std::string> CounterNames(const WorldDef& world);

// The keys a type's parameters name, in the order world.yaml writes them.
std::vector<std::string> ParamKeys(const PlannerRegistration& registration);

// Registers at static initialisation, for a planner's own source file.
struct PlannerRegistrar {
  explicit PlannerRegistrar(PlannerRegistration registration) { RegisterPlanner(std::move(registration)); }
};

}  // namespace dynav
