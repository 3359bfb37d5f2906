// LoadPlugin: dlopen, the entry point, the checks, then the registry.
#include <dlfcn.h>

#include <filesystem>
#include <map>
#include <mutex>

#include "dynav/input_error.h"
#include "dynav/plugin.h"

namespace dynav {
namespace {

// The types of each plugin loaded so far, by canonical path: loading one
// again (two worlds naming it, --plugin and plugins: both) is no error.
std::map<std::string, std::vector<std::string>>& Loaded() {
  static std::map<std::string, std::vector<std::string>> loaded;
  return loaded;
}

std::string Mismatches(const PluginInfo& theirs) {
  const PluginInfo ours = ThisBuildsPluginInfo(nullptr);
  std::string out;
  const auto compare = [&](const char* what, long long a, long long b) {
    if (a != b)
      out += std::string(out.empty() ? "" : ", ") + what + " " + std::to_string(a) + " (this dynav has " +
             std::to_string(b) + ")";
  };
  compare("plugin ABI", theirs.abi, ours.abi);
  compare("C++ ABI", theirs.cxx_abi, ours.cxx_abi);
  compare("C++11 string ABI", theirs.cxx11_strings, ours.cxx11_strings);
  compare("sizeof(PlannerDef)", static_cast<long long>(theirs.planner_def_size),
          static_cast<long long>(ours.planner_def_size));
  compare("sizeof(WorldDef)", static_cast<long long>(theirs.world_def_size),
          static_cast<long long>(ours.world_def_size));
  return out;
}

}  // namespace

std::vector<std::string> LoadPlugin(const std::string& path) {
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error))
    throw InputError(path, std::filesystem::exists(path, error) ? "the plugin is not a regular file"
                                                                : "no such plugin file");
  const std::string canonical = std::filesystem::canonical(path, error).string();
  if (const auto it = Loaded().find(canonical); it != Loaded().end()) return it->second;
  // RTLD_LOCAL: the plugin's own symbols stay its own; dynav's come from
  // the loading program, which exports them.
  void* library = dlopen(canonical.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) throw InputError(path, std::string("cannot load the plugin: ") + dlerror());
  using InfoFunction = const PluginInfo* (*)();
  const auto info_function = reinterpret_cast<InfoFunction>(dlsym(library, "dynav_plugin_info"));
  if (info_function == nullptr) {
    dlclose(library);
    throw InputError(path, "is no dynav plugin: it defines no dynav_plugin_info (DYNAV_PLUGIN in dynav/plugin.h)");
  }
  const PluginInfo* info = info_function();
  if (const std::string problems = Mismatches(*info); !problems.empty()) {
    dlclose(library);
    throw InputError(path, "was built for another dynav: " + problems + "; rebuild it against these headers");
  }
  PluginTypes types;
  if (info->register_types != nullptr) info->register_types(&types);
  if (types.empty()) {
    dlclose(library);
    throw InputError(path, "registers no planner type");
  }
  std::vector<std::string> names;
  for (const PlannerRegistration& type : types) {
    if (const PlannerRegistration* taken = FindPlannerType(type.type))
      throw InputError(path, "registers planner type '" + type.type + "', which " +
                                 (taken->origin == "built in" ? std::string("dynav has built in")
                                                              : "the plugin " + taken->origin + " registered"));
  }
  for (PlannerRegistration type : types) {
    type.origin = canonical;
    names.push_back(type.type);
    RegisterPlanner(std::move(type));
  }
  // Never unloaded: its planners' code and vtables must outlive every run.
  Loaded()[canonical] = names;
  return names;
}

}  // namespace dynav
