// CreatePlanner: a PlannerDef's planner from its type's registration.
#include <stdexcept>

#include "dynav/planner.h"
#include "dynav/planner_registry.h"

namespace dynav {

std::unique_ptr<Planner> CreatePlanner(const PlannerDef& def) {
  const PlannerRegistration* registration = FindPlannerType(def.type);
  if (registration == nullptr)
    throw std::invalid_argument("planner " + def.name + " has type '" + def.type +
                                "', which no planner registered");
  return registration->create(def);
}

}  // namespace dynav
