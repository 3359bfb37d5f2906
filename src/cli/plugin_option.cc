#include "cli/plugin_option.h"

#include "dynav/plugin.h"

namespace dynav::cli {

void AddPluginOption(ArgParser* parser, std::vector<std::string>* paths) {
  parser->AddRepeatedString("--plugin", paths, "PATH.so",
                            "load planner types from a plugin first (repeatable; docs/EMBEDDING.md)");
}

void LoadPlugins(const std::vector<std::string>& paths) {
  for (const std::string& path : paths) LoadPlugin(path);
}

}  // namespace dynav::cli
