// Joining the world folders of shards (`dynav merge`, `dynav sweep --merge`).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "report/manifest.h"
#include "dynav/run_record.h"
#include "dynav/world_def.h"

namespace dynav::cli {

// One world's merged folder, read and checked, not yet written.
struct MergedWorld {
  WorldDef world;  // the world as run, read from the first shard
  std::vector<RunRecord> records;
  std::vector<ManifestSource> sources;  // the shards' manifests
  bool partial = false;                 // merged with --partial despite a problem
  std::vector<int> missing_runs;        // run indices no shard holds
};

// Reads and joins the shards of world name (folders holding runs.csv,
// world.yaml and manifest.json), refusing shards of different experiments,
// another dynav, rows of another world and duplicate rows (docs/CLUSTER.md).
// Shards that do not make the whole experiment (interrupted, partial, mixed
// shard counts, a shard twice or missing, run indices missing) are an
// InputError too, unless partial: then each is a warning on stderr and the
// result says partial.
MergedWorld MergeWorld(const std::string& name, const std::vector<std::filesystem::path>& folders, bool partial);

}  // namespace dynav::cli
