// dynav check: validate world files without running them.
#include <cstdio>
#include <string>
#include <vector>

#include "cli/arg_parser.h"
#include "cli/plugin_option.h"
#include "cli/command.h"
#include "dynav/input_error.h"
#include "sim/placement_check.h"
#include "dynav/world_loader.h"

namespace dynav::cli {
namespace {

// "100x100", and the map it comes from: "65x81 map maps/den312d.map".
std::string SizeText(const ArenaDef& arena) {
  const std::string size = std::to_string(arena.width) + "x" + std::to_string(arena.height);
  return arena.map_path.empty() ? size : size + " map " + arena.map_path;
}

std::string Summary(const WorldDef& world) {
  const size_t obstacles = static_cast<size_t>(world.obstacles.AgentCount());
  std::string planners;
  for (const PlannerDef& planner : world.planners)
    planners += (planners.empty() ? "" : ",") + planner.name;
  return world.name + ", " + SizeText(world.arena) + ", " + std::to_string(obstacles) +
         " obstacles, planners " + planners;
}

int RunCheck(const Args& args) {
  ArgParser parser("check WORLD.yaml...",
                   "Reads and validates each world file without running it: prints\n"
                   "`OK FILE (summary)` for a valid file and FILE:LINE:COL: error: ... for\n"
                   "a bad one. Exits 2 when any file is bad.");
  std::vector<std::string> files, plugins;
  AddPluginOption(&parser, &plugins);
  parser.AddPositionals("WORLD.yaml", &files, "world files to check");
  if (!parser.Parse(args)) return kExitOk;
  LoadPlugins(plugins);
  if (files.empty()) throw InputError("dynav", "check needs at least one WORLD.yaml (see dynav check --help)");
  bool all_valid = true;
  for (const std::string& file : files) {
    try {
      const WorldDef world = LoadWorld(file);
      CheckEveryRunPlaces(world);  // what `run` would reject once started
      std::printf("OK %s (%s)\n", file.c_str(), Summary(world).c_str());
    } catch (const InputError& e) {
      std::fflush(stdout);
      std::fprintf(stderr, "%s\n", e.what());
      all_valid = false;
    }
  }
  return all_valid ? kExitOk : kExitBadInput;
}

const CommandRegistration kCheckRegistration(
    {"check", "validate world files without running them", RunCheck});

}  // namespace
}  // namespace dynav::cli
