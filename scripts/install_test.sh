#!/usr/bin/env bash
# Installs the Release build into build/install-test, builds the out-of-tree
# planner plugin of examples/greedy_planner against that prefix with
# find_package(dynav CONFIG), and runs it on a paper world.
set -euo pipefail
cd "$(dirname "$0")/.."
prefix=build/install-test
rm -rf "$prefix" build/example-greedy
cmake --install build --prefix "$prefix" >/dev/null
cmake -S examples/greedy_planner -B build/example-greedy -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$PWD/$prefix" >/dev/null
cmake --build build/example-greedy -j"$(nproc)" >/dev/null
out=$(build/example-greedy/greedy_planner worlds/paper/table1-sparse.yaml 5)
echo "$out"
# Every planner, the plugin's included, played all 5 runs.
for name in A B greedy; do
  grep -Eq "^$name: 5 runs, [0-5] reached, [0-5] crashed$" <<<"$out" ||
    { echo "install test: no 5 runs of planner $name" >&2; exit 1; }
done
