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
#include "cli/shard_merge.h"
#include "cli/world_outputs.h"
#include "dynav/atomic_file.h"
#include "report/build_info.h"
#include "report/experiment_check.h"
#include "dynav/input_error.h"
#include "report/report_files.h"
#include "report/sha256.h"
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

int RunMerge(const Args& args) {
  std::string out;
  ArgParser parser("merge --out DIR SHARD_DIR...",
                   "Joins the outputs of `dynav run --shard K/N` (one folder per shard, each "
                   "holding world folders with runs.csv, timings.csv and world.yaml) into "
                   "exactly what one unsharded run writes.");
  bool partial = false;
  parser.AddString("-o,--out", &out, "DIR", "output folder (required)");
  parser.AddFlag("--partial", &partial,
                 "merge even when shards or runs are missing or a shard was interrupted; the manifest says partial");
  std::vector<std::string> shard_dirs;
  parser.AddPositionals("SHARD_DIR", &shard_dirs, "the --out folders of the shards");
  if (!parser.Parse(args)) return kExitOk;
  if (out.empty()) throw InputError("dynav", "merge needs --out DIR (see dynav merge --help)");
  if (shard_dirs.empty())
    throw InputError("dynav", "merge needs at least one SHARD_DIR (see dynav merge --help)");

  // Read and check everything before writing anything: bad input leaves no output.
  std::map<std::string, MergedWorld> outputs;
  for (const auto& [name, folders] : FindWorldFolders(shard_dirs)) outputs[name] = MergeWorld(name, folders, partial);
  for (const auto& [name, merged] : outputs)
    CheckOutputTarget((fs::path(out) / name).string(), EstimatedFolderBytes(static_cast<int>(merged.records.size()), 1));
  for (const auto& [name, merged] : outputs) {
    OutputSet set((fs::path(out) / name).string());
    Manifest manifest = WorldManifest("merge", merged.world, 1, 1, merged.sources);
    manifest.partial = merged.partial;
    manifest.missing_runs = merged.missing_runs;
    StageWorldFolder(&set, "", merged.world, merged.world.arena.map_resolved_path, merged.records, {}, manifest);
    set.Commit();
  }
  for (const auto& [name, merged] : outputs)
    std::fputs(FormatSummaryText(merged.world, Summarize(merged.world, merged.records)).c_str(), stdout);
  return kExitOk;
}

const CommandRegistration kMerge({"merge", "join the outputs of sharded runs", RunMerge});

}  // namespace
}  // namespace dynav::cli
