// The dynav subcommands. Each lives in its own cmd_*.cc file and registers
// itself here, so adding a command touches no shared table.
#pragma once

#include <string>
#include <vector>

namespace dynav::cli {

using Args = std::vector<std::string>;

struct Command {
  const char* name;
  const char* summary;  // one line for `dynav --help`
  int (*run)(const Args& args);  // args after the command name; returns exit status
};

// Registers a command at static-initialisation time.
struct CommandRegistration {
  explicit CommandRegistration(const Command& command);
};

const std::vector<Command>& Commands();

// Exit statuses (SPEC section 5).
constexpr int kExitOk = 0;
constexpr int kExitInternal = 1;
constexpr int kExitBadInput = 2;

}  // namespace dynav::cli
