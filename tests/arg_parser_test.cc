// The command line's rules (src/cli/arg_parser.cc), tried through the dynav
// program as a user types them: short options, `--`, repeated options,
// defaults in --help, --help on every command, exit statuses and messages.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"

namespace dynav::testing {
namespace {

constexpr char kWorld[] = "worlds/paper/table1-sparse.yaml";

size_t CountLines(const std::string& text) {
  size_t lines = 0;
  for (char c : text) lines += c == '\n';
  return lines;
}

// The command names `dynav --help` lists under "commands:".
std::vector<std::string> CommandNames() {
  const CliResult help = RunDynav("--help");
  std::istringstream in(help.out);
  std::vector<std::string> names;
  bool listing = false;
  for (std::string line; std::getline(in, line);) {
    if (line == "commands:") {
      listing = true;
    } else if (listing && line.rfind("  ", 0) == 0) {
      names.push_back(line.substr(2, line.find(' ', 2) - 2));
    } else if (listing) {
      break;
    }
  }
  return names;
}

TEST(ArgParserTest, ShortOptionsBeforeTheWorld) {
  const auto out = FreshTempDir("short-options");
  const CliResult r = RunDynav("run -j 2 -n 3 -q -o '" + out.string() + "' " + kWorld);
  ASSERT_EQ(r.status, 0) << r.err;
  // Header plus 3 runs for each of A, B, C and O.
  EXPECT_EQ(CountLines(ReadFile(out / "table1-sparse" / "runs.csv")), 13u);
}

TEST(ArgParserTest, ShortOptionWithTheValueAttachedIsTheLongOne) {
  const auto short_out = FreshTempDir("attached-short");
  const auto long_out = FreshTempDir("attached-long");
  ASSERT_EQ(RunDynav(std::string("run ") + kWorld + " -n2 -s7 -q -o '" + short_out.string() + "'").status, 0);
  ASSERT_EQ(RunDynav(std::string("run ") + kWorld + " --runs=2 --seed 7 --quiet --out '" + long_out.string() + "'")
                .status,
            0);
  const std::string runs = ReadFile(short_out / "table1-sparse" / "runs.csv");
  EXPECT_FALSE(runs.empty());
  EXPECT_EQ(runs, ReadFile(long_out / "table1-sparse" / "runs.csv"));
}

TEST(ArgParserTest, DoubleDashEndsTheOptions) {
  const auto out = FreshTempDir("double-dash");
  const CliResult ok = RunDynav("run -n 1 -q -o '" + out.string() + "' -- " + kWorld);
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_TRUE(std::filesystem::exists(out / "table1-sparse" / "runs.csv"));
  // After `--` an option name is a file name.
  const CliResult r = RunDynav("check -- --runs");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "--runs: error: cannot read world file: No such file or directory\n");
}

TEST(ArgParserTest, RepeatedOptionIsAnError) {
  const auto out = FreshTempDir("repeated");
  const CliResult r = RunDynav(std::string("run ") + kWorld + " --runs 2 --runs 3 --quiet --out '" + out.string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "dynav: error: option --runs given 2 times; give it once (see dynav run --help)\n");
  EXPECT_TRUE(std::filesystem::is_empty(out));
  // The short and the long name are one option; flags count too.
  EXPECT_EQ(RunDynav(std::string("run ") + kWorld + " -n 2 --runs 2 -q").status, 2);
  const CliResult flag = RunDynav(std::string("run ") + kWorld + " -n 1 -q --quiet");
  EXPECT_EQ(flag.status, 2);
  EXPECT_EQ(flag.err, "dynav: error: option --quiet given 2 times; give it once (see dynav run --help)\n");
}

TEST(ArgParserTest, BadUsageIsOneErrorLineAndExitTwo) {
  struct Case {
    std::string args;
    std::string err;
  };
  const std::vector<Case> cases = {
      {std::string("run ") + kWorld + " --runs abc",
       "dynav: error: --runs expects an integer in [1, 1000000], got 'abc'\n"},
      {std::string("run ") + kWorld + " -j 0", "dynav: error: --jobs expects an integer in [1, 256], got '0'\n"},
      {std::string("run ") + kWorld + " --bogus", "dynav: error: unknown option '--bogus' (see dynav run --help)\n"},
      {std::string("run ") + kWorld + " -x", "dynav: error: unknown option '-x' (see dynav run --help)\n"},
      {"paper extra", "dynav: error: unexpected argument 'extra' (see dynav paper --help)\n"},
      {"merge --out", ""},  // CLI11's words; checked below for the option's name
  };
  for (const Case& c : cases) {
    const CliResult r = RunDynav(c.args);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_EQ(CountLines(r.err), 1u) << c.args << ": " << r.err;
    EXPECT_EQ(r.err.rfind("dynav: error: ", 0), 0u) << r.err;
    if (!c.err.empty()) EXPECT_EQ(r.err, c.err) << c.args;
    EXPECT_TRUE(r.out.empty()) << c.args;
  }
  EXPECT_NE(RunDynav("merge --out").err.find("--out"), std::string::npos);
}

TEST(ArgParserTest, HelpShowsTheDefaults) {
  const CliResult run = RunDynav("run --help");
  ASSERT_EQ(run.status, 0);
  EXPECT_EQ(run.out.rfind("usage: dynav run WORLD.yaml... [options]\n", 0), 0u) << run.out;
  EXPECT_NE(run.out.find("-j,--jobs J"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("the output is the same for every J (default: 1)"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("output folder (default: out)"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("(default: the world's `runs`)"), std::string::npos) << run.out;
  const CliResult paper = RunDynav("paper --help");
  EXPECT_NE(paper.out.find("paired runs per table (default: 500)"), std::string::npos) << paper.out;
  EXPECT_NE(paper.out.find("(default: out/paper)"), std::string::npos) << paper.out;
  // A machine's core count is no default to print: the help is the same everywhere.
  EXPECT_NE(paper.out.find("the default is this machine's core count\n"), std::string::npos) << paper.out;
}


TEST(ArgParserTest, EveryCommandHasHelp) {
  const std::vector<std::string> names = CommandNames();
  EXPECT_GE(names.size(), 7u);
  for (const std::string& name : names) {
    for (const char* flag : {" --help", " -h"}) {
      const CliResult r = RunDynav(name + flag);
      EXPECT_EQ(r.status, 0) << name;
      EXPECT_EQ(r.out.rfind("usage: dynav " + name, 0), 0u) << r.out;
      EXPECT_NE(r.out.find("-h,--help"), std::string::npos) << r.out;
      EXPECT_TRUE(r.err.empty()) << r.err;
    }
  }
}

}  // namespace
}  // namespace dynav::testing
