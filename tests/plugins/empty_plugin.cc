// A plugin whose registration adds no type: LoadPlugin refuses it.
#include "dynav/plugin.h"

namespace {
void RegisterNone(dynav::PluginTypes*) {}
}  // namespace

DYNAV_PLUGIN(RegisterNone)
