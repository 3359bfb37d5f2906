// Plugins: shared libraries that add planner types to dynav without a build
// of its own. `dynav run --plugin PATH.so`, a world file's `plugins:` list and
// Python's dynav.load_plugin load them (docs/EMBEDDING.md, "Plugins").
//
// A plugin compiles against dynav's headers, links none of its libraries
// (the program that loads it supplies them) and says, in one source file:
//   void RegisterTypes(dynav::PluginTypes* types) {
//     types->push_back(dynav::RegistrationOf<GainParams, GainPlanner>("gain-planner"));
//   }
//   DYNAV_PLUGIN(RegisterTypes)
#pragma once

#include <string>
#include <vector>

#include "dynav/planner_registry.h"
#include "dynav/world_def.h"

// Raised whenever a type a plugin shares with dynav changes its layout or
// meaning (PlannerDef, PlannerParams, Planner, PlanOutput, RunContext, ...).
// 2 (2026-12-18): generic PlanDiagnostics (overlays, counters), counters in
// PlannerRegistration, RunContext::model. 3 (2026-12-18): RobotDef::sensor
// (robot.sensor).
#define DYNAV_PLUGIN_ABI 3

namespace dynav {

using PluginTypes = std::vector<PlannerRegistration>;

// What a plugin tells the loader about itself. Every field but register_types
// is compared with the loading program's: a difference is an error, never a
// crash later.
struct PluginInfo {
  int abi = 0;                  // DYNAV_PLUGIN_ABI
  long cxx_abi = 0;             // __GXX_ABI_VERSION
  int cxx11_strings = 0;        // _GLIBCXX_USE_CXX11_ABI
  unsigned long planner_def_size = 0;  // sizeof(PlannerDef), a cheap check of the headers
  unsigned long world_def_size = 0;    // sizeof(WorldDef)
  void (*register_types)(PluginTypes* types) = nullptr;
};

// The info of a plugin built against these headers.
inline PluginInfo ThisBuildsPluginInfo(void (*register_types)(PluginTypes*)) {
  PluginInfo info;
  info.abi = DYNAV_PLUGIN_ABI;
  info.cxx_abi = __GXX_ABI_VERSION;
  info.cxx11_strings = _GLIBCXX_USE_CXX11_ABI;
  info.planner_def_size = sizeof(PlannerDef);
  info.world_def_size = sizeof(WorldDef);
  info.register_types = register_types;
  return info;
}

// Loads the plugin at path (once per canonical path) and registers its
// types; returns their names. Throws InputError naming path for a missing
// file, a library that is no dynav plugin or registers nothing, a mismatch of
// PluginInfo, or a type whose name is taken.
std::vector<std::string> LoadPlugin(const std::string& path);

}  // namespace dynav

// Defines the one entry point the loader looks up, `dynav_plugin_info`.
#define DYNAV_PLUGIN(register_types)                                                        \
  extern "C" __attribute__((visibility("default"))) const dynav::PluginInfo* dynav_plugin_info() { \
    static const dynav::PluginInfo info = dynav::ThisBuildsPluginInfo(register_types);      \
    return &info;                                                                           \
  }
