#!/usr/bin/env bash
# Whole-process cost of `dynav paper` without figures (simulation and tables):
# CPU, wall and peak memory at 20 runs per world on one thread, and at 1000
# runs per world on two. Run from the repository root after building.
set -euo pipefail
exe="${1:-build/dynav}"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
measure() {
  /usr/bin/time -f "%U %S %e %M" "$exe" paper --no-figures --quiet --out "$out/p" "$@" 2>&1 >/dev/null |
    tail -1 | awk -v args="$*" '{printf "%-22s cpu %.2f s  wall %.2f s  peak %.1f MB\n", args, $1 + $2, $3, $4 / 1024}'
}
measure --runs 20 --jobs 1
measure --runs 1000 --jobs 2
