// The subcommands' command-line parser: a thin layer over CLI11 that keeps
// CLI11 in one file and gives every command the same rules. Options take
// `--name VALUE`, `--name=VALUE` or, when they have one, a short form
// (`-j 2`, `-j2`); `--` ends the options; an option given twice, an unknown
// option or a bad value is an InputError (exit 2); `-h`/`--help` prints the
// help, defaults included.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "cli/command.h"

namespace dynav::cli {

class ArgParser {
 public:
  // usage: the synopsis after "dynav", e.g. "run WORLD.yaml... [options]".
  ArgParser(std::string usage, std::string description);
  ~ArgParser();
  ArgParser(const ArgParser&) = delete;
  ArgParser& operator=(const ArgParser&) = delete;

  // names: the long name and optionally a short one, CLI11 style: "--out" or
  // "-o,--out" ("out" alone means "--out"). The help shows the default: *out as it is when the option is
  // added (a string's when it is not empty, an integer's when it lies in
  // [min_value, max_value]). A default outside those is a sentinel ("the
  // world's own"), which the help text must then put in words.
  void AddFlag(const std::string& names, bool* out, const std::string& help);
  void AddString(const std::string& names, std::string* out, const std::string& metavar,
                 const std::string& help);
  void AddInt(const std::string& names, long long* out, const std::string& metavar,
              const std::string& help, long long min_value, long long max_value);
  // An option that may be given many times, one value each time, kept in
  // order (e.g. --vary A=1 --vary B=2); the repeat check skips it.
  void AddRepeatedString(const std::string& names, std::vector<std::string>* out, const std::string& metavar,
                         const std::string& help);
  // The arguments that are not options, in order; name is shown in the help.
  void AddPositionals(const std::string& name, std::vector<std::string>* out, const std::string& help);
  // The one argument that is not an option (a second is "unexpected
  // argument"); *out stays empty when none is given.
  void AddPositional(const std::string& name, std::string* out, const std::string& help);

  // Parses args. Returns false when --help was asked for (the help has then
  // been printed). Bad usage throws InputError.
  bool Parse(const Args& args);

  void PrintHelp() const;

  // Whether the option (its long name, "--every") was on the command line.
  bool Given(const std::string& long_name) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// "A,B" -> {"A", "B"} (empty items dropped): --planners.
std::vector<std::string> SplitList(const std::string& text);

// --shard K/N with 1 <= K <= N; anything else is an InputError.
void ParseShard(const std::string& text, int* index, int* count);

}  // namespace dynav::cli
