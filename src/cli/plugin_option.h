// --plugin PATH.so, for the commands that read world files (dynav/plugin.h).
#pragma once

#include <string>
#include <vector>

#include "cli/arg_parser.h"

namespace dynav::cli {

// Adds the repeatable --plugin option, filling paths.
void AddPluginOption(ArgParser* parser, std::vector<std::string>* paths);
// Loads each plugin, before any world names its types; a bad one is an
// InputError naming it.
void LoadPlugins(const std::vector<std::string>& paths);

}  // namespace dynav::cli
