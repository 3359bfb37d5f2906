#!/usr/bin/env bash
# Spreads 10000 paired runs of one world over 20 Slurm array tasks, then
# merges them. Submit from the dynav checkout after building it:
#
#   jobid=$(sbatch --parsable docs/examples/slurm_array.sh worlds/paper/table1-sparse.yaml)
#   sbatch --dependency=afterok:$jobid --wrap \
#     "build/dynav merge --out results/merged results/shard-*"
#
#SBATCH --job-name=dynav
#SBATCH --array=1-20
#SBATCH --cpus-per-task=2
#SBATCH --time=00:30:00
#SBATCH --output=results/slurm-%A_%a.out
set -euo pipefail
world="$1"
shards="${SLURM_ARRAY_TASK_COUNT:-20}"
k="${SLURM_ARRAY_TASK_ID}"
# Shard k of N runs the run indices i with i mod N == k-1: shards never
# overlap, and each run's seed depends only on (world seed, i).
build/dynav run "$world" --runs 10000 --shard "$k/$shards" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --quiet --out "results/shard-$k"
