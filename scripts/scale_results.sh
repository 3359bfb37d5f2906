#!/usr/bin/env bash
# Runs bench/scale_bench and writes bench/results/<machine>/scale.csv
# (planner, side, obstacles, us_per_tick, bare_physics_us_per_tick, ratio);
# with gnuplot installed (a docs-time tool only) it also renders
# docs/images/scaling_side.png and docs/images/scaling_obstacles.png.
#
#   scripts/scale_results.sh [machine]    # machine defaults to epyc-2core
#
# Expects a Release build in ./build. Extra benchmark flags may be passed in
# SCALE_BENCH_FLAGS (e.g. --benchmark_filter=/1000/).
set -euo pipefail
cd "$(dirname "$0")/.."
machine="${1:-epyc-2core}"
out="bench/results/${machine}"
mkdir -p "${out}" docs/images
json="$(mktemp)"
trap 'rm -f "${json}"' EXIT

# shellcheck disable=SC2086
build/bench/scale_bench --benchmark_format=json --benchmark_out_format=json \
  --benchmark_out="${json}" ${SCALE_BENCH_FLAGS:-} >/dev/null

python3 - "${json}" "${out}/scale.csv" <<'EOF'
import csv, json, sys

runs = json.load(open(sys.argv[1]))["benchmarks"]
bare, rows = {}, []
for b in runs:
    if b.get("run_type", "iteration") != "iteration":
        continue
    parts = b["name"].split("/")
    side, obstacles = int(parts[1]), int(parts[2])
    us = b["per_tick"] * 1e6
    if parts[0] == "BM_BarePhysics":
        bare[(side, obstacles)] = us
    else:
        rows.append((b["label"], side, obstacles, us))
with open(sys.argv[2], "w", newline="") as f:
    w = csv.writer(f, lineterminator="\n")
    w.writerow(["planner", "side", "obstacles", "us_per_tick", "bare_physics_us_per_tick", "ratio"])
    for planner, side, obstacles, us in sorted(rows):
        b = bare.get((side, obstacles))
        w.writerow([planner, side, obstacles, f"{us:.1f}",
                    "" if b is None else f"{b:.1f}", "" if b is None else f"{us / b:.2f}"])
EOF
echo "wrote ${out}/scale.csv"

if ! command -v gnuplot >/dev/null; then
  echo "gnuplot not found: plots not rendered" >&2
  exit 0
fi
# One line per planner and obstacle count (x = side), or per planner and side
# (x = obstacle count), bare physics dashed.
gnuplot -e "csv='${out}/scale.csv'; machine='${machine}'" scripts/scale_plots.gp
echo "wrote docs/images/scaling_side.png docs/images/scaling_obstacles.png"
