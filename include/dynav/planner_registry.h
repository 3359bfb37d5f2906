// Planners by type name: a world file's `type: astar` finds its registration
// here, which reads and checks the planner's own keys and builds the planner.
//
// A planner of one's own registers from its own file (examples/):
//   const dynav::PlannerRegistrar kRegistrar({"my-planner", {"gain"}, ReadGain, Create});
// and world files then say `type: my-planner`.
#pragma once

#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "dynav/planner.h"
#include "dynav/world_def.h"

namespace dynav {

// A planner's entry in a world file as its registration reads it. Every
// failure is one `FILE:LINE:COL: error: planners.NAME.KEY: ...` at the key.
class PlannerParams {
 public:
  virtual ~PlannerParams() = default;
  virtual bool Has(const std::string& key) const = 0;
  // The number at key, within [min, max] ((min, max] when min_open).
  virtual double Number(const std::string& key, double min,
                        double max = std::numeric_limits<double>::infinity(),
                        bool min_open = false) const = 0;
  // The integer at key (plain digits: `2.0` and `1e1` fail), within [min, max].
  virtual int Integer(const std::string& key, int min, int max) const = 0;
  // The index in words of the word at key.
  virtual int Choice(const std::string& key, const std::vector<std::string>& words) const = 0;
  [[noreturn]] virtual void Fail(const std::string& key, const std::string& message) const = 0;
};

struct PlannerRegistration {
  std::string type;               // the world file's `type:` word
  std::vector<std::string> keys;  // keys only this type reads (beyond type, heuristic,
                                  // safety_margin and sensing_radius)
  // Reads the keys present into def (def.params and def.words for a type of
  // one's own);
  // may be empty when keys is.
  std::function<void(const PlannerParams& params, PlannerDef* def)> read;
  PlannerFactory create;
};

// Adds a type; throws std::logic_error when the name is taken.
void RegisterPlanner(PlannerRegistration registration);
// The registration of type, or null.
const PlannerRegistration* FindPlannerType(const std::string& type);
// Every registered type, built-in ones first, then in registration order.
std::vector<const PlannerRegistration*> PlannerTypes();

// Registers at static initialisation, for a planner's own source file.
struct PlannerRegistrar {
  explicit PlannerRegistrar(PlannerRegistration registration) {
    RegisterPlanner(std::move(registration));
  }
};

}  // namespace dynav
