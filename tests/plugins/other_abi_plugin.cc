// A plugin that says it was built for another plugin ABI: LoadPlugin refuses
// it before calling anything of it.
#include "dynav/plugin.h"

namespace {
void RegisterNothingYet(dynav::PluginTypes*) {}
}  // namespace

extern "C" __attribute__((visibility("default"))) const dynav::PluginInfo* dynav_plugin_info() {
  static dynav::PluginInfo info = dynav::ThisBuildsPluginInfo(RegisterNothingYet);
  info.abi = DYNAV_PLUGIN_ABI + 1;
  return &info;
}
