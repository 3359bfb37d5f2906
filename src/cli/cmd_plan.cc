// dynav plan: one A* query on a static MovingAI map, for trying the planner
// by hand.
#include <cstdio>
#include <string>
#include <vector>

#include "base/number_format.h"
#include "base/text_input.h"
#include "cli/arg_parser.h"
#include "cli/command.h"
#include "cli/static_map.h"
#include "dynav/astar.h"
#include "dynav/input_error.h"
#include "dynav/movingai.h"

namespace dynav::cli {
namespace {

// "X,Y" in file coordinates; must be a passable cell of the map.
Cell ParseEndpoint(const std::string& option, const std::string& value, const MovingAiMap& map) {
  const size_t comma = value.find(',');
  Cell c;
  if (comma == std::string::npos || !ParseInt(std::string_view(value).substr(0, comma), &c.x) ||
      !ParseInt(std::string_view(value).substr(comma + 1), &c.y))
    throw InputError("dynav", "--" + option + " expects X,Y (integers), got '" + value + "'");
  if (!map.Contains(c) || map.IsBlockedInFile(c))
    throw InputError("dynav", "--" + option + " " + value + " is " +
                                  (map.Contains(c) ? "a blocked cell" : "outside the map"));
  return c;
}

int RunPlan(const Args& args) {
  std::string from;
  std::string to;
  std::string heuristic_name = "euclidean";
  ArgParser parser("plan MAP.map --from X,Y --to X,Y [--heuristic H]",
                   "Finds the shortest 8-connected path without corner cutting on a MovingAI\n"
                   "map and prints its length, the number of expanded cells and the path as\n"
                   "X,Y pairs. Coordinates are the map file's: x the column, y the row from\n"
                   "the top.");
  parser.AddString("--from", &from, "X,Y", "start cell");
  parser.AddString("--to", &to, "X,Y", "goal cell");
  parser.AddString("--heuristic", &heuristic_name, "H", kHeuristicHelp);
  std::string map_path;
  parser.AddPositional("MAP.map", &map_path, "a MovingAI map file");
  if (!parser.Parse(args)) return kExitOk;
  if (map_path.empty()) throw InputError("dynav", "plan expects one MAP.map (see dynav plan --help)");
  if (from.empty() || to.empty()) throw InputError("dynav", "plan needs --from X,Y and --to X,Y");
  const SearchOptions options{ParseHeuristic(heuristic_name), false};

  const MovingAiMap map = LoadMovingAiMap(map_path);
  const Cell start = ParseEndpoint("from", from, map);
  const Cell goal = ParseEndpoint("to", to, map);
  const PathResult r =
      AstarSearch().Find(ArenaGrid(map), map.FileToArena(start), map.FileToArena(goal), options);
  if (r.status != SearchStatus::kFound) {
    std::printf("no path\nexpanded: %d\n", r.expanded);
    return kExitOk;
  }
  std::printf("length: %s\nexpanded: %d\npath:", FormatFixed(r.length, 8).c_str(), r.expanded);
  for (Cell c : r.cells) {
    const Cell f = map.ArenaToFile(c);
    std::printf(" %d,%d", f.x, f.y);
  }
  std::printf("\n");
  return kExitOk;
}

const CommandRegistration kPlanRegistration({"plan", "shortest path between two cells of a MovingAI map", RunPlan});

}  // namespace
}  // namespace dynav::cli
