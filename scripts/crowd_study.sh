#!/usr/bin/env bash
# The crowd study (issue 24): every planner the crowd worlds list, on
# CrowdNav's circle crossing of 5 agents and square crossing of 20
# (worlds/crowd/), with the grid robot (A, B, C, O, ORCA, SF, APF) and with a
# holonomic one (A, B, ORCA, SF, DWA; the same crowds run for run). The
# agents do not see the robot, so O bounds the grid planners run by run.
# The ORCA paper's circle of 250 agents joins them (grid and holonomic
# robot): a run of it costs seconds where the others cost milliseconds, so
# it runs last; each world's wall time goes to OUT/WORLD.time.
# Then scripts/crowd_study_report.py writes docs/CROWDS.md from the runs.csv
# files.
# usage: scripts/crowd_study.sh DYNAV [RUNS [OUT]]   (defaults: 500 runs, /tmp/dynav-crowds)
set -euo pipefail
cd "$(dirname "$0")/.."
dynav="$(realpath "$1")"
runs="${2:-500}"
out="${3:-/tmp/dynav-crowds}"
mkdir -p "$out"
worlds="${CROWD_STUDY_WORLDS:-circle-crossing-5 square-crossing-20 circle-crossing-5-holonomic square-crossing-20-holonomic orca-circle-250 orca-circle-250-holonomic}"
for world in $worlds; do
  echo "== $world ($(date +%T))"
  start=$(date +%s)
  "$dynav" run "worlds/crowd/$world.yaml" --runs "$runs" --jobs 2 --quiet --out "$out" >"$out/$world.txt"
  echo $(( $(date +%s) - start )) >"$out/$world.time"
done
/usr/bin/python3 scripts/crowd_study_report.py "$out" "$runs"
