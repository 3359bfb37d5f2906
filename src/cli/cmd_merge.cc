// dynav merge --out DIR SHARD_DIR...: joins the outputs of `dynav run --shard`.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "base/text_input.h"
#include "cli/arg_parser.h"
#include "cli/command.h"
#include "cli/world_outputs.h"
#include "dynav/atomic_file.h"
#include "dynav/build_info.h"
#include "dynav/experiment_check.h"
#include "dynav/input_error.h"
#include "dynav/report_files.h"
#include "dynav/sha256.h"
#include "dynav/world_loader.h"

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
      // Names starting with '.' are no world's: staging folders a killed dynav left (output_set.h).
      if (entry.is_directory() && entry.path().filename().string()[0] != '.' &&
          fs::exists(entry.path() / "runs.csv"))
        folders.insert(entry);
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

// One world's merged folder, read and checked, not yet written.
struct MergedWorld {
  WorldDef world;  // the world as run, read from the first shard
  std::vector<RunRecord> records;
  std::vector<ManifestSource> sources;  // the shards' manifests
};

// Reads and joins one world's shards, refusing shards of different
// experiments (docs/CLUSTER.md).
MergedWorld MergeWorld(const std::string& name, const std::vector<fs::path>& folders) {
  MergedWorld merged;
  std::vector<std::vector<RunRecord>> shards;
  std::vector<std::string> shard_names;
  Experiment first;
  for (const fs::path& folder : folders) {
    const Experiment shard = ReadFolderExperiment(folder.string());
    if (shards.empty()) {
      first = shard;
    } else {
      RequireSameExperiment(shard, first, {false, false, "merge joins the shards of one experiment only"});
    }
    const fs::path runs_path = folder / "runs.csv";
    shard_names.push_back(runs_path.string());
    shards.push_back(ParseRunsCsv(ReadTextFile(runs_path.string(), "file"), runs_path.string()));
    for (const RunRecord& r : shards.back()) {
      if (r.world != name)
        throw InputError(runs_path.string(),
                         "holds runs of world '" + r.world + "', not '" + name + "'");
    }
    RequireRunSeeds(shard.world, shards.back(), runs_path.string());
    if (fs::exists(folder / "timings.csv")) {
      const fs::path timings_path = folder / "timings.csv";
      ParseTimingsCsv(ReadTextFile(timings_path.string(), "file"), timings_path.string(), &shards.back());
    }
    const std::string manifest = (folder / kManifestName).string();
    merged.sources.push_back({"shard", folder.string(), Sha256Hex(ReadTextFile(manifest, "file"))});
  }
  // The merged folder says which dynav made it, so it must be the one that made the runs.
  if (first.version != DynavVersion() || first.commit != DynavCommit())
    throw InputError(first.where, "dynav version differs: " + first.version + " " + first.commit + " in " +
                                      first.where + ", " + DynavVersion() + " " + DynavCommit() +
                                      " in this dynav (merge with the dynav that ran the shards)");
  merged.records = MergeRecords(shards, shard_names);
  WarnAboutGaps(name, merged.records);
  if (first.world.name != name)
    throw InputError((fs::path(first.where) / kWorldCopyName).string(),
                     "names world '" + first.world.name + "' but its folder is '" + name + "'");
  merged.world = first.world;
  return merged;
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
  std::map<std::string, MergedWorld> outputs;
  for (const auto& [name, folders] : FindWorldFolders(shard_dirs)) outputs[name] = MergeWorld(name, folders);
  for (const auto& [name, merged] : outputs) CheckOutputFolder((fs::path(out) / name).string());
  for (const auto& [name, merged] : outputs) {
    OutputSet set((fs::path(out) / name).string());
    StageWorldFolder(&set, "", merged.world, merged.world.arena.map_resolved_path, merged.records, {},
                     WorldManifest("merge", merged.world, 1, 1, merged.sources));
    set.Commit();
  }
  for (const auto& [name, merged] : outputs)
    std::fputs(FormatSummaryText(merged.world, Summarize(merged.world, merged.records)).c_str(), stdout);
  return kExitOk;
}

const CommandRegistration kMerge({"merge", "join the outputs of sharded runs", RunMerge});

}  // namespace
}  // namespace dynav::cli
