// The registry of planner types: the built-in ones, then those registered
// from their own files (PlannerRegistrar).
#include <stdexcept>

#include "dynav/planner.h"
#include "dynav/planner_registry.h"
#include "plan/apf_planner.h"
#include "plan/astar_planner.h"
#include "plan/oracle_planner.h"
#include "plan/predictive_planner.h"

namespace dynav {
namespace {

// Built in: listed here rather than registered statically, because a static
// library drops an object file nothing refers to (and its registrar with it).
std::vector<PlannerRegistration>& Registry() {
  static std::vector<PlannerRegistration> registry = {AstarRegistration(), ApfRegistration(),
                                                        PredictiveRegistration(), OracleRegistration()};
  return registry;
}

}  // namespace

void RegisterPlanner(PlannerRegistration registration) {
  if (FindPlannerType(registration.type) != nullptr)
    throw std::logic_error("planner type '" + registration.type + "' is registered twice");
  Registry().push_back(std::move(registration));
}

const PlannerRegistration* FindPlannerType(const std::string& type) {
  for (const PlannerRegistration& r : Registry())
    if (r.type == type) return &r;
  return nullptr;
}

std::vector<const PlannerRegistration*> PlannerTypes() {
  std::vector<const PlannerRegistration*> types;
  for (const PlannerRegistration& r : Registry()) types.push_back(&r);
  return types;
}

std::unique_ptr<Planner> CreatePlanner(const PlannerDef& def) {
  const PlannerRegistration* registration = FindPlannerType(def.TypeName());
  if (registration == nullptr)
    throw std::invalid_argument("planner " + def.name + " has type '" + def.TypeName() +
                                "', which no planner registered");
  return registration->create(def);
}

}  // namespace dynav
