#!/usr/bin/env bash
# Fault injection (issue 26): kill -9 `dynav run` or `dynav sweep` at random
# moments, resume, and check that the final folder equals an uninterrupted
# one's, byte for byte, and that the journals kept every run finished before
# the kill (docs/ROBUSTNESS.md, "Checkpoints").
# usage: scripts/kill_resume_trials.sh DYNAV [TRIALS [RUNS [MODE]]]
#   MODE run (the default): `run worlds/paper/table1-sparse.yaml --runs RUNS --jobs 2`,
#     compared by runs.csv;
#   MODE sweep: `sweep worlds/paper/table1-sparse.yaml --vary obstacles.count=1,5,10
#     --runs RUNS --jobs 2 --no-plots` (3 cells of RUNS runs), compared by every
#     file but manifest.json and timings.csv (times, hosts, command lines).
#   Defaults: 50 trials of 500 runs.
# Prints one line per trial and a summary; exits 1 at the first mismatch.
set -euo pipefail
cd "$(dirname "$0")/.."
dynav="$(realpath "$1")"
trials="${2:-50}"
runs="${3:-500}"
mode="${4:-run}"
world=worlds/paper/table1-sparse.yaml
tmp="$(mktemp -d /tmp/dynav-kill.XXXXXX)"
trap 'rm -rf "$tmp"' EXIT

# set_cmd FOLDER: the command into FOLDER (the output folder of the set) as
# the array cmd, run directly so that $! is dynav's own process; where its
# journals go; how two folders are compared; how many rows a folder holds.
case "$mode" in
  run)
    name=table1-sparse
    cells=1
    set_cmd() { cmd=("$dynav" run "$world" --runs "$runs" --jobs 2 --quiet --out "$(dirname "$1")"); }
    journals() { ls "$(dirname "$1")/.$name.journal" 2>/dev/null || true; }
    same() { cmp -s "$1/runs.csv" "$2/runs.csv"; }
    rows_done() { [ -f "$1/runs.csv" ] && echo $(($(wc -l <"$1/runs.csv") - 1)) || echo 0; }
    ;;
  sweep)
    name=sweep
    cells=3
    set_cmd() {
      cmd=("$dynav" sweep "$world" --vary obstacles.count=1,5,10 --runs "$runs" --jobs 2 --quiet --no-plots --out "$1")
    }
    journals() { ls "$(dirname "$1")/.$name.journals/"*.journal 2>/dev/null || true; }
    same() { diff -r -q -x manifest.json -x timings.csv "$1" "$2" >/dev/null; }
    rows_done() { cat "$1"/cells/*/runs.csv 2>/dev/null | grep -c -v '^world,' || true; }
    ;;
  *)
    echo "usage: $0 DYNAV [TRIALS [RUNS [run|sweep]]]" >&2
    exit 2
    ;;
esac
total=$((runs * cells))

start=$(date +%s.%N)
set_cmd "$tmp/ref/$name"
"${cmd[@]}" >/dev/null
whole=$(awk "BEGIN{print $(date +%s.%N) - $start}")
echo "$mode, uninterrupted: $whole s for $total runs"

rows_per_run=$(($(rows_done "$tmp/ref/$name") / total))  # one row per planner
kept_total=0 redone_total=0 max_gap=0
for trial in $(seq 1 "$trials"); do
  out="$tmp/t$trial"
  folder="$out/$name"
  delay=$(awk -v s="$RANDOM" -v w="$whole" 'BEGIN{srand(s); printf "%.3f", 0.05 + rand() * w}')
  set_cmd "$folder"
  "${cmd[@]}" >/dev/null 2>&1 &
  pid=$!
  sleep "$delay"
  kill -9 "$pid" 2>/dev/null || true
  killed_at=$(date +%s.%N)
  wait "$pid" 2>/dev/null || true
  # How long before the kill a journal was last appended to: the runs a kill
  # can lose are those finished in that gap (none, when each finished run is
  # appended at once).
  newest=$(journals "$folder" | xargs -r stat -c %.9Y | sort -n | tail -1)
  gap=-
  if [ -n "$newest" ]; then
    gap=$(awk -v k="$killed_at" -v m="$newest" 'BEGIN{printf "%.3f", k - m}')
    max_gap=$(awk -v a="$max_gap" -v b="$gap" 'BEGIN{print (b > a ? b : a)}')
  fi
  journal_rows=0
  for j in $(journals "$folder"); do journal_rows=$((journal_rows + $(grep -c -v '^#' "$j" || true))); done
  kept=$((journal_rows / rows_per_run))
  # A kill after the folder was written: its rows count instead.
  folder_rows=$(rows_done "$folder")
  [ "$kept" -eq 0 ] && kept=$((folder_rows / rows_per_run))
  # Every staging folder of the killed process is removed by the resume.
  "${cmd[@]}" --resume >/dev/null
  if ! same "$tmp/ref/$name" "$folder"; then
    echo "trial $trial: FAIL: the folder differs from the uninterrupted $mode's (kill after $delay s)"
    exit 1
  fi
  leftovers=$(find "$out" -maxdepth 1 -name ".*" | wc -l)
  if [ "$leftovers" -ne 0 ]; then
    echo "trial $trial: FAIL: left behind: $(find "$out" -maxdepth 1 -name '.*')"
    exit 1
  fi
  redone=$((total - kept))
  kept_total=$((kept_total + kept))
  redone_total=$((redone_total + redone))
  echo "trial $trial: killed after $delay s, $kept runs kept, $redone redone, last append $gap s before the kill, folder identical"
  rm -rf "$out"
done
echo "all $trials $mode trials: folder identical; $kept_total runs kept, $redone_total redone;" \
  "longest time from the journals' last append to the kill: $max_gap s"
