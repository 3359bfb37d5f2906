#!/usr/bin/env bash
# The kinematics study (issue 23): the eight worlds of worlds/kinematics/
# (the four paper worlds, each with a holonomic and a unicycle robot; the
# paper world's seed and obstacles) with every planner they list: A, B,
# orca, sf, dwa, C and O. Each world is one `dynav run`, its wall time
# written to OUT/times.csv. Then scripts/kinematics_study_report.py writes
# docs/KINEMATICS.md from the runs.csv files: per world each planner's crash
# rate, time to goal, path length (and jerk, when runs.csv has it), and the
# issue's two checks run by run (O reaches the goal wherever another planner
# does; C's crash rate at most 1.2 x O's + 0.02).
# The worlds run cheapest first (20-run timings of 2026-12-18 in
# docs/KINEMATICS.md); KINEMATICS_STUDY_WORLDS names a subset, to redo one
# or to split the study; a world whose runs.csv is already in OUT with
# RUNS runs is not run again.
# usage: scripts/kinematics_study.sh DYNAV [RUNS [OUT]]   (defaults: 500 runs, /tmp/dynav-kinematics)
set -euo pipefail
cd "$(dirname "$0")/.."
dynav="$(realpath "$1")"
runs="${2:-500}"
out="${3:-/tmp/dynav-kinematics}"
mkdir -p "$out"
worlds="${KINEMATICS_STUDY_WORLDS:-table3-holonomic table3-unicycle table1-holonomic table2-holonomic table4-holonomic table1-unicycle table2-unicycle table4-unicycle}"
[ -f "$out/times.csv" ] || echo "world,runs,wall_seconds" >"$out/times.csv"
for world in $worlds; do
  csv="$out/$world/runs.csv"
  if [ -f "$csv" ] && [ "$(python3 -c "import csv,sys; print(len({r['run'] for r in csv.DictReader(open(sys.argv[1]))}))" "$csv")" = "$runs" ]; then
    echo "== $world: already run ($csv)"
    continue
  fi
  echo "== $world ($(date +%T))"
  start=$(date +%s.%N)
  "$dynav" run "worlds/kinematics/$world.yaml" --runs "$runs" --jobs 2 --quiet --out "$out" >"$out/$world.txt"
  end=$(date +%s.%N)
  echo "$world,$runs,$(python3 -c "print('%.1f' % ($end - $start))")" >>"$out/times.csv"
done
/usr/bin/python3 scripts/kinematics_study_report.py "$out" "$runs"
