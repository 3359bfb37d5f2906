#include "cli/shard_merge.h"

#include <cstdio>
#include <map>

#include "cli/world_outputs.h"
#include "dynav/build_info.h"
#include "dynav/experiment_check.h"
#include "dynav/input_error.h"
#include "dynav/report_files.h"
#include "dynav/sha256.h"
#include "base/text_input.h"

namespace dynav::cli {

namespace fs = std::filesystem;

namespace {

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

}  // namespace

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

}  // namespace dynav::cli
