#!/usr/bin/env bash
# The GNU parallel recipe of docs/CLUSTER.md: four shards of a sweep run by
# `parallel`, joined by `dynav sweep --merge`, give every file of the same
# sweep run at once (all but manifest.json and timings.csv).
# usage: tests/cluster/parallel_sweep_test.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
dynav="$(pwd)/${1:-build}/dynav"
command -v parallel >/dev/null || { echo "parallel_sweep_test: FAIL: GNU parallel is not installed (apt-get install parallel)"; exit 1; }
tmp="$(mktemp -d /tmp/dynav-parallel.XXXXXX)"
trap 'rm -rf "$tmp"' EXIT

sweep=(worlds/paper/table1-sparse.yaml --vary obstacles.count=1,5 --vary obstacles.max_speed=0.5,1 --runs 8 --no-plots --quiet)
parallel --will-cite -j 2 "$dynav" sweep "${sweep[@]}" --shard {}/4 --out "$tmp/shards/{}" ::: 1 2 3 4 >/dev/null
"$dynav" sweep "${sweep[@]}" --merge --out "$tmp/merged" "$tmp"/shards/{1,2,3,4} >/dev/null
"$dynav" sweep "${sweep[@]}" --out "$tmp/local" >/dev/null
diff -r -x manifest.json -x timings.csv "$tmp/local" "$tmp/merged" >/dev/null ||
  { echo "parallel_sweep_test: FAIL: the merged shards differ from the local sweep"; exit 1; }
echo "parallel_sweep_test: 4 shards run by GNU parallel merged: $(cd "$tmp/local" && find . -type f ! -name manifest.json ! -name timings.csv | wc -l) files byte-identical to the local sweep"
