// dynav scen: answers a MovingAI scenario file with the static A* planner and
// checks every length against the file's optimum.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "base/number_format.h"
#include "cli/arg_parser.h"
#include "cli/command.h"
#include "cli/static_map.h"
#include "dynav/astar.h"
#include "dynav/input_error.h"
#include "dynav/movingai.h"

namespace dynav::cli {
namespace {

// The optimal lengths carry 5-8 decimals; below length 1 the tolerance stays
// absolute so a zero-length instance does not demand exact equality.
constexpr double kRelativeTolerance = 1e-4;

bool IsOptimal(double length, double optimal) {
  return std::abs(length - optimal) <= kRelativeTolerance * std::max(optimal, 1.0);
}

int RunScen(const Args& args) {
  long long limit = -1;
  std::string heuristic_name = "euclidean";
  ArgParser parser("scen MAP.map SCEN.scen [--limit N] [--heuristic H]",
                   "Answers every instance of a MovingAI scenario file with A* by jump point\n"
                   "search (8-connected, no corner cutting) and prints one CSV row per\n"
                   "instance, coordinates as in the files (y down), us = microseconds of the\n"
                   "query. The last line counts the instances whose length matches the\n"
                   "optimum within 1e-4 relative; the exit status is 1 when any does not.");
  parser.AddInt("--limit", &limit, "N", "answer only the first N instances (default: all)", 0, 1LL << 40);
  parser.AddString("--heuristic", &heuristic_name, "H", kHeuristicHelp);
  std::vector<std::string> files;
  parser.AddPositionals("FILE", &files, "MAP.map, then SCEN.scen");
  if (!parser.Parse(args)) return kExitOk;
  if (files.size() != 2) throw InputError("dynav", "scen expects MAP.map and SCEN.scen (see dynav scen --help)");
  const SearchOptions options{ParseHeuristic(heuristic_name), false};

  const MovingAiMap map = LoadMovingAiMap(files[0]);
  std::vector<MovingAiInstance> instances = LoadMovingAiScenario(files[1], map);
  if (limit >= 0 && static_cast<size_t>(limit) < instances.size()) instances.resize(limit);

  const PlanningGrid grid = ArenaGrid(map);
  AstarSearch search;
  int optimal_count = 0;
  std::printf("id,sx,sy,gx,gy,optimal,found,expanded,us\n");
  for (size_t id = 0; id < instances.size(); ++id) {
    const MovingAiInstance& in = instances[id];
    const auto begin = std::chrono::steady_clock::now();
    const PathResult r = search.Find(grid, map.FileToArena(in.start), map.FileToArena(in.goal), options);
    const std::chrono::duration<double, std::micro> us = std::chrono::steady_clock::now() - begin;
    const bool found = r.status == SearchStatus::kFound;
    if (found && IsOptimal(r.length, in.optimal)) ++optimal_count;
    const std::string length = found ? FormatFixed(r.length, 8) : "none";
    std::printf("%zu,%d,%d,%d,%d,%s,%s,%d,%s\n", id, in.start.x, in.start.y, in.goal.x, in.goal.y,
                FormatFixed(in.optimal, 8).c_str(), length.c_str(), r.expanded, FormatFixed(us.count(), 1).c_str());
  }
  std::printf("%d of %zu optimal\n", optimal_count, instances.size());
  return optimal_count == static_cast<int>(instances.size()) ? kExitOk : kExitInternal;
}

const CommandRegistration kScenRegistration({"scen", "answer a MovingAI scenario file and check optimality", RunScen});

}  // namespace
}  // namespace dynav::cli
