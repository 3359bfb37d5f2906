// `dynav sweep --slurm N`: the sbatch array script (one task per shard) and
// the merge step, written instead of running (docs/CLUSTER.md).
#pragma once

#include <string>
#include <vector>

namespace dynav::cli {

struct SlurmSweep {
  std::string dynav;                 // absolute path of this dynav
  std::string workdir;               // absolute; the jobs run there
  std::vector<std::string> args;     // `dynav sweep` arguments shared by shards and merge
  std::string out;                   // absolute --out folder of --slurm
  int shards = 1;
  int cpus = 1;                      // per task (--jobs)
  std::string job_name;
};

// sweep.sbatch: an array 1..N whose task K runs `dynav sweep ARGS --shard K/N
// --out OUT/shards/K`, each shard logging to OUT/logs/shard-K.log.
std::string FormatSlurmArray(const SlurmSweep& sweep);

// merge.sh: `dynav sweep ARGS --merge --out OUT/sweep OUT/shards/1 ...`;
// runnable by bash or as a Slurm job (it carries #SBATCH lines).
std::string FormatSlurmMerge(const SlurmSweep& sweep);

// text in single quotes for a POSIX shell.
std::string ShellQuote(const std::string& text);

}  // namespace dynav::cli
