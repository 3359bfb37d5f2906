// dynav run: simulate worlds and write runs.csv, summaries and traces.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "cli/arg_parser.h"
#include "cli/progress_bar.h"
#include "dynav/atomic_file.h"
#include "dynav/batch.h"
#include "dynav/input_error.h"
#include "dynav/report_files.h"
#include "dynav/summary.h"
#include "dynav/world_loader.h"

namespace dynav::cli {
namespace {

std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) parts.push_back(item);
  return parts;
}

void ParseShard(const std::string& text, int* index, int* count) {
  int k = 0, n = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &k, &n, &tail) != 2 || n < 1 || k < 1 || k > n)
    throw InputError("dynav", "--shard expects K/N with 1 <= K <= N, got '" + text + "'");
  *index = k;
  *count = n;
}

std::string ReadWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

int RunCommand(const Args& args) {
  ArgParser parser("run WORLD.yaml... [options]",
                   "Simulates every run of each world with each planner and writes\n"
                   "DIR/NAME/runs.csv, timings.csv, summary.md, summary.json and world.yaml\n"
                   "(NAME is the world's name), then prints the summary.");
  long long runs = 0, seed = -1, jobs = 1;
  std::string planners, out = "out", shard;
  bool trace = false, quiet = false;
  parser.AddInt("runs", &runs, "N", "number of runs (default: the world's `runs`)", 1, 1000000);
  parser.AddInt("seed", &seed, "S", "world seed (default: the world's `seed`)", 0,
                std::numeric_limits<long long>::max());
  parser.AddString("planners", &planners, "A,B", "planners to run (default: all in the world)");
  parser.AddInt("jobs", &jobs, "J", "worker threads (output is the same for every J)", 1, 256);
  parser.AddString("out", &out, "DIR", "output folder (default: out)");
  parser.AddString("shard", &shard, "K/N", "run only the run indices i with i mod N == K-1");
  parser.AddFlag("trace", &trace, "also write trace.csv: every body at every substep");
  parser.AddFlag("quiet", &quiet, "no progress bar");
  std::vector<std::string> paths;
  if (!parser.Parse(args, &paths)) return kExitOk;
  if (paths.empty()) throw InputError("dynav", "run needs at least one WORLD.yaml (see dynav run --help)");

  BatchOptions options;
  options.planners = SplitList(planners);
  options.jobs = static_cast<int>(jobs);
  options.trace = trace;
  if (!shard.empty()) ParseShard(shard, &options.shard_index, &options.shard_count);

  // Read and check every world before running any, so bad input stops the
  // command before it writes anything.
  std::vector<WorldDef> worlds;
  std::set<std::string> names;
  for (const std::string& path : paths) {
    WorldDef world = LoadWorld(path);
    if (seed >= 0) world.seed = static_cast<std::uint64_t>(seed);
    if (runs > 0) world.runs = static_cast<int>(runs);
    if (!names.insert(world.name).second)
      throw InputError(path, "another world given also has the name '" + world.name +
                                 "'; each world needs its own output folder");
    SelectPlanners(world, options.planners);  // unknown planner names fail here
    worlds.push_back(std::move(world));
  }

  for (size_t w = 0; w < worlds.size(); ++w) {
    const WorldDef& world = worlds[w];
    options.runs = world.runs;
    ProgressBar bar(world.name, quiet);
    options.progress = [&bar](int done, int total) { bar.Update(done, total); };
    const BatchResult result = RunBatch(world, options);
    bar.Finish();

    // Each world's folder appears whole once its runs are done.
    std::vector<NamedFile> files = FormatWorldReport(world, result.records);
    files.push_back({"world.yaml", ReadWholeFile(world.source_path)});
    if (trace) files.push_back({"trace.csv", result.trace_csv});
    const std::string folder = (std::filesystem::path(out) / world.name).string();
    WriteFilesAtomic(folder, files);
    std::printf("%s", FormatSummaryText(world, Summarize(world, result.records)).c_str());
    std::printf("  written to %s/\n%s", folder.c_str(), w + 1 < worlds.size() ? "\n" : "");
  }
  return kExitOk;
}

const CommandRegistration kRegistration(
    {"run", "simulate worlds and write runs.csv, summary.md, summary.json", RunCommand});

}  // namespace
}  // namespace dynav::cli
