// The checks by which merge and --resume refuse to mix experiments
// (docs/CLUSTER.md).
#pragma once

#include <string>
#include <vector>

#include "report/manifest.h"
#include "dynav/run_record.h"
#include "dynav/world_def.h"

namespace dynav {

// One experiment: the world as run and the dynav that ran it.
struct Experiment {
  std::string where;  // a folder, or "this command"
  WorldDef world;
  std::string version;
  std::string commit;
  int shard_index = 1;  // --shard K/N of the runs
  int shard_count = 1;
  bool partial = false;  // a merge that lacked runs (merge --partial)
};

struct SameExperimentRules {
  bool runs_may_grow = false;  // b may ask for more runs than a (a --resume that extends a batch)
  bool same_shard = false;     // --resume stays in its shard; merge joins different ones
  std::string purpose;         // ends the message, e.g. "merge joins shards of one experiment only"
};

// The experiment that wrote an output folder: its manifest.json and its
// world.yaml, after checking that world.yaml and runs.csv still have the
// digests the manifest gives them. Throws InputError.
Experiment ReadFolderExperiment(const std::string& folder);

// Throws one InputError, at a.where, naming a.where, b.where and the first
// field that differs: dynav (version and commit), the shard when the rules
// say so, then the world's keys in file order (seed, runs, ...,
// planners.B.influence_radius), the planners named as one list.
void RequireSameExperiment(const Experiment& a, const Experiment& b, const SameExperimentRules& rules);

// Every record's seed must be its run's seed from world.seed; file names
// the rows in the message.
void RequireRunSeeds(const WorldDef& world, const std::vector<RunRecord>& records, const std::string& file);

}  // namespace dynav
