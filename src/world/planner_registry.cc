// The registry of planner types. Planners register into it from their own
// files (PlannerRegistrar) or from plugins; the world loader looks types up.
#include "dynav/planner_registry.h"

#include "dynav/run_record.h"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace dynav {
namespace {

// A function's static, so registrars in any file may run first.
std::vector<PlannerRegistration>& Registry() {
  static std::vector<PlannerRegistration> registry;
  return registry;
}

// Collects the keys a parameter struct names.
class KeyList : public ParamVisitor {
 public:
  void Number(const char* key, double*, double, double, bool) override { keys.push_back(key); }
  void Integer(const char* key, int*, int, int) override { keys.push_back(key); }
  void Word(const char* key, int*, const std::vector<std::string>&) override { keys.push_back(key); }
  std::vector<std::string> keys;
};

}  // namespace

bool IsCounterName(const std::string& name) {
  // The other columns of runs.csv, and "message", a key of Python's records:
  // a counter's column would shadow them.
  if (name == "message") return false;
  for (const char* column : kRunsCsvHeadColumns)
    if (name == column) return false;
  for (const char* column : kRunsCsvTailColumns)
    if (name == column) return false;
  if (IsMotionColumn(name)) return false;
  if (name.empty() || !(name[0] >= 'a' && name[0] <= 'z')) return false;
  return std::all_of(name.begin(), name.end(),
                     [](char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_'; });
}

void RegisterPlanner(PlannerRegistration registration) {
  if (registration.type.empty()) throw std::logic_error("a planner type needs a name");
  if (!registration.make_params || !registration.create)
    throw std::logic_error("planner type '" + registration.type + "' lacks make_params or create");
  for (const std::string& counter : registration.counters)
    if (!IsCounterName(counter))
      throw std::logic_error("planner type '" + registration.type + "': counter '" + counter +
                             "' is not lower_snake_case");
  if (const PlannerRegistration* taken = FindPlannerType(registration.type))
    throw std::logic_error("planner type '" + registration.type + "' (" + registration.origin +
                           ") is registered already (" + taken->origin + ")");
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
  // By name: static registrars run in link order, which no one should see.
  std::sort(types.begin(), types.end(),
            [](const PlannerRegistration* a, const PlannerRegistration* b) { return a->type < b->type; });
  return types;
}

std::unique_ptr<PlannerParams> ParamsOrDefaults(const PlannerDef& def, const PlannerRegistration& registration) {
  return def.params.empty() ? registration.make_params() : def.params.get()->Clone();
}

std::vector<std::string> CounterNames(const WorldDef& world) {
  std::set<std::string> names;
  for (const PlannerDef& planner : world.planners)
    if (const PlannerRegistration* r = FindPlannerType(planner.type)) names.insert(r->counters.begin(), r->counters.end());
  // A crowd's runs count the robot's discomfort (not a planner's counter,
  // but a column like one: only crowd worlds have it).
  if (world.obstacles.IsCrowd()) names.insert(kDiscomfortCounter);
  std::vector<std::string> columns(names.begin(), names.end());
  // A continuous robot's motion metrics, after the counters.
  if (world.robot.kinematics.continuous())
    columns.insert(columns.end(), std::begin(kRunsCsvMotionColumns), std::end(kRunsCsvMotionColumns));
  return columns;
}

std::vector<std::string> ParamKeys(const PlannerRegistration& registration) {
  KeyList list;
  registration.make_params()->Visit(list);
  return list.keys;
}

}  // namespace dynav
