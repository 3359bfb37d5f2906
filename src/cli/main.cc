// dynav: compare path planners among moving obstacles.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "cli/command.h"
#include "report/build_info.h"
#include "dynav/input_error.h"
#include "report/manifest.h"

namespace dynav::cli {
namespace {

std::vector<Command>& MutableCommands() {
  static std::vector<Command> commands;
  return commands;
}

void PrintUsage(std::FILE* out) {
  std::fprintf(out,
               "usage: dynav COMMAND [ARGS...]\n\n"
               "Simulates a mobile robot crossing an arena of moving obstacles and\n"
               "compares path planners: the paper's A (A* replanning every tick) and B\n"
               "(A* with a potential field that switches on for obstacles on a collision\n"
               "course), dynav's C (type predictive: a space-time search against the\n"
               "sensed obstacles' predicted paths) and the bound O (type oracle: the same\n"
               "search against the run's true obstacle future). A world file names its\n"
               "planners (docs/WORLD_FORMAT.md).\n\ncommands:\n");
  for (const Command& c : Commands()) std::fprintf(out, "  %-8s %s\n", c.name, c.summary);
  std::fprintf(out, "\n`dynav COMMAND --help` describes one command.\n");
}

}  // namespace

CommandRegistration::CommandRegistration(const Command& command) {
  auto& commands = MutableCommands();
  auto at = commands.begin();
  while (at != commands.end() && std::strcmp(at->name, command.name) < 0) ++at;
  commands.insert(at, command);
}

const std::vector<Command>& Commands() { return MutableCommands(); }

}  // namespace dynav::cli

int main(int argc, char** argv) {
  using namespace dynav::cli;
  dynav::RecordInvocation(argc, argv);  // for the manifests of output folders
  if (argc < 2) {
    PrintUsage(stderr);
    return kExitBadInput;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    PrintUsage(stdout);
    return kExitOk;
  }
  if (name == "--version") {
    std::printf("dynav %s (%s)\n", dynav::DynavVersion(), dynav::DynavCommit());
    return kExitOk;
  }
  for (const Command& c : Commands()) {
    if (name != c.name) continue;
    try {
      return c.run(Args(argv + 2, argv + argc));
    } catch (const dynav::InputError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return kExitBadInput;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "dynav: internal error: %s\n", e.what());
      return kExitInternal;
    }
  }
  std::fprintf(stderr, "dynav: unknown command '%s' (see dynav --help)\n", name.c_str());
  return kExitBadInput;
}
