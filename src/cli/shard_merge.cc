#include "cli/shard_merge.h"

#include <cstdio>
#include <map>

#include "cli/earlier_runs.h"
#include "cli/world_outputs.h"
#include "report/build_info.h"
#include "report/experiment_check.h"
#include "dynav/input_error.h"
#include "report/report_files.h"
#include "report/sha256.h"
#include "base/text_input.h"

namespace dynav::cli {

namespace fs = std::filesystem;

namespace {

// What makes the shards less than the whole experiment, known before their
// rows are joined: interrupted or partial folders, mixed shard counts, and a
// shard given twice or left out.
std::vector<std::string> FindShardProblems(const std::vector<Experiment>& shards) {
  std::vector<std::string> problems;
  std::map<int, std::string> index_owner;
  for (const Experiment& e : shards) {
    if (fs::exists(fs::path(e.where) / kResumeNote))
      problems.push_back(e.where + " was interrupted (" + kResumeNote + "): finish it with --resume first");
    if (e.partial) problems.push_back(e.where + " is itself a partial merge");
    if (e.shard_count != shards.front().shard_count)
      problems.push_back("mixed shard counts: " + shards.front().where + " is shard " +
                         std::to_string(shards.front().shard_index) + "/" + std::to_string(shards.front().shard_count) +
                         ", " + e.where + " is " + std::to_string(e.shard_index) + "/" + std::to_string(e.shard_count));
    else if (!index_owner.emplace(e.shard_index, e.where).second)
      problems.push_back(index_owner[e.shard_index] + " and " + e.where + " are both shard " +
                         std::to_string(e.shard_index) + "/" + std::to_string(e.shard_count));
  }
  const int count = shards.front().shard_count;
  for (int k = 1; k <= count && problems.empty(); ++k)
    if (!index_owner.count(k))
      problems.push_back("shard " + std::to_string(k) + "/" + std::to_string(count) + " is not among the folders given");
  return problems;
}

// The run indices at which some planner of the world as run has no row.
std::vector<int> MissingRuns(const WorldDef& world, const std::vector<RunRecord>& records) {
  std::map<int, size_t> rows_of_run;
  for (const RunRecord& r : records) ++rows_of_run[r.run];
  std::vector<int> missing;
  for (int run = 0; run < world.runs; ++run)
    if (rows_of_run[run] < world.planners.size()) missing.push_back(run);
  return missing;
}

}  // namespace

MergedWorld MergeWorld(const std::string& name, const std::vector<fs::path>& folders, bool partial) {
  MergedWorld merged;
  std::vector<Experiment> experiments;
  std::vector<std::vector<RunRecord>> shards;
  std::vector<std::string> shard_names;
  Experiment first;
  for (const fs::path& folder : folders) {
    const Experiment shard = ReadFolderExperiment(folder.string());
    experiments.push_back(shard);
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
  std::vector<std::string> problems = FindShardProblems(experiments);
  auto refuse_unless_partial = [&] {
    if (!problems.empty() && !partial)
      throw InputError(folders.front().string(), problems.front() + "; merge joins whole experiments only (merge "
                                                                    "--partial joins what there is and marks the "
                                                                    "manifest partial)");
  };
  refuse_unless_partial();  // before the rows: shards given twice would be duplicates
  merged.records = MergeRecords(shards, shard_names);
  merged.missing_runs = MissingRuns(first.world, merged.records);
  if (!merged.missing_runs.empty())
    problems.push_back(std::to_string(merged.missing_runs.size()) + " of " + std::to_string(first.world.runs) +
                       " run indices are missing (first: " + std::to_string(merged.missing_runs.front()) + ")");
  refuse_unless_partial();
  for (const std::string& p : problems) std::fprintf(stderr, "dynav merge: warning: %s: %s\n", name.c_str(), p.c_str());
  merged.partial = !problems.empty();
  if (first.world.name != name)
    throw InputError((fs::path(first.where) / kWorldCopyName).string(),
                     "names world '" + first.world.name + "' but its folder is '" + name + "'");
  merged.world = first.world;
  return merged;
}

}  // namespace dynav::cli
