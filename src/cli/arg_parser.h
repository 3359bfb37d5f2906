// A small command-line parser shared by the subcommands: --name VALUE or
// --name=VALUE options, boolean flags, positionals, and --help.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "cli/command.h"

namespace dynav::cli {

class ArgParser {
 public:
  // usage: the synopsis after "dynav", e.g. "run WORLD.yaml... [options]".
  ArgParser(std::string usage, std::string description);

  void AddFlag(const std::string& name, bool* out, const std::string& help);
  void AddString(const std::string& name, std::string* out, const std::string& metavar,
                 const std::string& help);
  void AddInt(const std::string& name, long long* out, const std::string& metavar,
              const std::string& help, long long min_value, long long max_value);

  // Parses args and returns the positionals. Returns false when --help was
  // asked for (the help has then been printed). Bad usage throws InputError.
  bool Parse(const Args& args, std::vector<std::string>* positionals);

  void PrintHelp() const;

 private:
  struct Option {
    std::string name;
    std::string metavar;  // empty for flags
    std::string help;
    std::function<void(const std::string&)> set;
  };
  const Option* Find(const std::string& name) const;

  std::string usage_;
  std::string description_;
  std::vector<Option> options_;
};

}  // namespace dynav::cli
