// dynav merge --out DIR SHARD_DIR...: joins the outputs of `dynav run --shard`.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "cli/arg_parser.h"
#include "cli/command.h"
#include "cli/world_outputs.h"
#include "dynav/atomic_file.h"
#include "dynav/input_error.h"
#include "dynav/report_files.h"
#include "dynav/world_loader.h"
#include "world/text_input.h"

namespace dynav::cli {
namespace {

namespace fs = std::filesystem;


// The world folders (those holding runs.csv) of every shard, by world name.
std::map<std::string, std::vector<fs::path>> FindWorldFolders(
    const std::vector<std::string>& shard_dirs) {
  std::map<std::string, std::vector<fs::path>> worlds;
  for (const std::string& shard : shard_dirs) {
    std::error_code ec;
    if (!fs::is_directory(shard, ec)) throw InputError(shard, "not a folder");
    std::set<fs::path> folders;  // sorted, so the order is the same everywhere
    for (const auto& entry : fs::directory_iterator(shard, ec)) {
      if (entry.is_directory() && fs::exists(entry.path() / "runs.csv")) folders.insert(entry);
    }
    if (ec) throw InputError(shard, "cannot list: " + ec.message());
    if (folders.empty()) throw InputError(shard, "no world folder with a runs.csv inside");
    for (const fs::path& folder : folders) worlds[folder.filename().string()].push_back(folder);
  }
  return worlds;
}

// Complains on stderr when some run indices are missing: a shard left out.
void WarnAboutGaps(const std::string& world, const std::vector<RunRecord>& records) {
  std::map<std::string, std::pair<int, int>> count_and_max;
  for (const RunRecord& r : records) {
    auto& [count, max_run] = count_and_max[r.planner];
    ++count;
    max_run = std::max(max_run, r.run);
  }
  for (const auto& [planner, stats] : count_and_max) {
    if (stats.first != stats.second + 1)
      std::fprintf(stderr, "dynav merge: warning: %s, planner %s: %d runs, but indices reach %d\n",
                   world.c_str(), planner.c_str(), stats.first, stats.second);
  }
}

// Reads and joins one world's shards; returns the files of its merged folder.
std::vector<NamedFile> MergeWorld(const std::string& name, const std::vector<fs::path>& folders,
                                  std::string* console_summary) {
  std::vector<std::vector<RunRecord>> shards;
  std::vector<std::string> shard_names;
  std::string world_text;
  fs::path world_path;
  for (const fs::path& folder : folders) {
    const fs::path runs_path = folder / "runs.csv";
    shard_names.push_back(runs_path.string());
    shards.push_back(ParseRunsCsv(ReadTextFile(runs_path.string(), "file"), runs_path.string()));
    for (const RunRecord& r : shards.back()) {
      if (r.world != name)
        throw InputError(runs_path.string(),
                         "holds runs of world '" + r.world + "', not '" + name + "'");
    }
    if (fs::exists(folder / "timings.csv")) {
      const fs::path timings_path = folder / "timings.csv";
      ParseTimingsCsv(ReadTextFile(timings_path.string(), "file"), timings_path.string(), &shards.back());
    }
    const fs::path this_world = folder / kWorldCopyName;
    if (!fs::exists(this_world)) throw InputError(this_world.string(), "missing");
    const std::string text = ReadTextFile(this_world.string(), "file");
    if (world_path.empty()) {
      world_path = this_world;
      world_text = text;
    } else if (text != world_text) {
      throw InputError(this_world.string(), "differs from " + world_path.string() +
                                                ": the shards ran different world files");
    }
  }
  const std::vector<RunRecord> merged = MergeRecords(shards, shard_names);
  WarnAboutGaps(name, merged);

  const WorldDef world = LoadWorld(world_path.string());
  if (world.name != name)
    throw InputError(world_path.string(),
                     "names world '" + world.name + "' but its folder is '" + name + "'");
  std::vector<NamedFile> files = WorldFolderFiles(world, merged, world_text);
  *console_summary += FormatSummaryText(world, Summarize(world, merged));
  return files;
}

int RunMerge(const Args& args) {
  std::string out;
  ArgParser parser("merge --out DIR SHARD_DIR...",
                   "Joins the outputs of `dynav run --shard K/N` (one folder per shard, each "
                   "holding world folders with runs.csv, timings.csv and world.yaml) into "
                   "exactly what one unsharded run writes.");
  parser.AddString("-o,--out", &out, "DIR", "output folder (required)");
  std::vector<std::string> shard_dirs;
  parser.AddPositionals("SHARD_DIR", &shard_dirs, "the --out folders of the shards");
  if (!parser.Parse(args)) return kExitOk;
  if (out.empty()) throw InputError("dynav", "merge needs --out DIR (see dynav merge --help)");
  if (shard_dirs.empty())
    throw InputError("dynav", "merge needs at least one SHARD_DIR (see dynav merge --help)");

  // Read and check everything before writing anything: bad input leaves no output.
  std::map<std::string, std::vector<NamedFile>> outputs;
  std::string console_summary;
  for (const auto& [name, folders] : FindWorldFolders(shard_dirs))
    outputs[name] = MergeWorld(name, folders, &console_summary);
  for (const auto& [name, files] : outputs)
    WriteFilesAtomic((fs::path(out) / name).string(), files);
  std::fputs(console_summary.c_str(), stdout);
  return kExitOk;
}

const CommandRegistration kMerge({"merge", "join the outputs of sharded runs", RunMerge});

}  // namespace
}  // namespace dynav::cli
