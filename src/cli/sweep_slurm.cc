#include "cli/sweep_slurm.h"

namespace dynav::cli {
namespace {

std::string Command(const SlurmSweep& sweep) {
  std::string line = ShellQuote(sweep.dynav) + " sweep";
  for (const std::string& arg : sweep.args) line += " " + ShellQuote(arg);
  return line;
}

}  // namespace

std::string ShellQuote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string FormatSlurmArray(const SlurmSweep& s) {
  const std::string n = std::to_string(s.shards);
  return "#!/bin/bash\n"
         "# Written by dynav sweep --slurm: one array task per shard of the sweep.\n"
         "# Submit:  jid=$(sbatch --parsable " + ShellQuote(s.out + "/sweep.sbatch") + ")\n"
         "#          sbatch --dependency=afterok:$jid " + ShellQuote(s.out + "/merge.sh") + "\n"
         "# or wait: sbatch --wait " + ShellQuote(s.out + "/sweep.sbatch") + " && bash " +
         ShellQuote(s.out + "/merge.sh") + "\n"
         "#SBATCH --job-name=" + s.job_name + "\n"
         "#SBATCH --array=1-" + n + "\n"
         "#SBATCH --cpus-per-task=" + std::to_string(s.cpus) + "\n"
         "#SBATCH --ntasks=1\n"
         "#SBATCH --chdir=" + s.workdir + "\n"
         "#SBATCH --output=" + s.out + "/logs/shard-%a.log\n"
         "set -euo pipefail\n"
         "k=\"${SLURM_ARRAY_TASK_ID:?not a Slurm array task}\"\n"
         "exec " + Command(s) + " --quiet --shard \"$k/" + n + "\" --out " + ShellQuote(s.out + "/shards") + "/\"$k\"\n";
}

std::string FormatSlurmMerge(const SlurmSweep& s) {
  std::string shards;
  for (int k = 1; k <= s.shards; ++k) shards += " " + ShellQuote(s.out + "/shards/" + std::to_string(k));
  return "#!/bin/bash\n"
         "# Written by dynav sweep --slurm: joins the shards of sweep.sbatch into\n"
         "# " + s.out + "/sweep (sweep.csv, plots, report.html), exactly what one\n"
         "# unsharded `dynav sweep` writes. Run it with bash, or with sbatch after the array.\n"
         "#SBATCH --job-name=" + s.job_name + "-merge\n"
         "#SBATCH --ntasks=1\n"
         "#SBATCH --chdir=" + s.workdir + "\n"
         "#SBATCH --output=" + s.out + "/logs/merge.log\n"
         "set -euo pipefail\n"
         "cd " + ShellQuote(s.workdir) + "\n"
         "exec " + Command(s) + " --quiet --merge --out " + ShellQuote(s.out + "/sweep") + shards + "\n";
}

}  // namespace dynav::cli
