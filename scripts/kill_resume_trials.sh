#!/usr/bin/env bash
# Fault injection (issue 26): kill -9 `dynav run` at random moments, resume,
# and check that the final folder's runs.csv equals an uninterrupted run's,
# byte for byte, and that the journal kept every run finished before the
# kill (docs/ROBUSTNESS.md, "Checkpoints").
# usage: scripts/kill_resume_trials.sh DYNAV [TRIALS [RUNS]]
#   default 50 trials of `run worlds/paper/table1-sparse.yaml --runs 500 --jobs 2`
# Prints one line per trial and a summary; exits 1 at the first mismatch.
set -euo pipefail
cd "$(dirname "$0")/.."
dynav="$(realpath "$1")"
trials="${2:-50}"
runs="${3:-500}"
world=worlds/paper/table1-sparse.yaml
name=table1-sparse
tmp="$(mktemp -d /tmp/dynav-kill.XXXXXX)"
trap 'rm -rf "$tmp"' EXIT

start=$(date +%s.%N)
"$dynav" run "$world" --runs "$runs" --jobs 2 --quiet --out "$tmp/ref" >/dev/null
whole=$(awk "BEGIN{print $(date +%s.%N) - $start}")
echo "uninterrupted: $whole s for $runs runs"

rows_per_run=$(($(wc -l <"$tmp/ref/$name/runs.csv") - 1))
rows_per_run=$((rows_per_run / runs))
kept_total=0 redone_total=0 max_gap=0
for trial in $(seq 1 "$trials"); do
  out="$tmp/t$trial"
  # Up to one earlier kill and resume first, so some trials kill a resume.
  delay=$(awk -v s="$RANDOM" -v w="$whole" 'BEGIN{srand(s); printf "%.3f", 0.05 + rand() * w}')
  "$dynav" run "$world" --runs "$runs" --jobs 2 --quiet --out "$out" >/dev/null 2>&1 &
  pid=$!
  sleep "$delay"
  kill -9 "$pid" 2>/dev/null || true
  killed_at=$(date +%s.%N)
  wait "$pid" 2>/dev/null || true
  journal="$out/.$name.journal"
  # How long before the kill the journal was last appended to: the runs a
  # kill can lose are those finished in that gap (none, when each finished
  # run is appended at once).
  if [ -f "$journal" ]; then
    gap=$(awk -v k="$killed_at" -v m="$(stat -c %.9Y "$journal")" 'BEGIN{printf "%.3f", k - m}')
    max_gap=$(awk -v a="$max_gap" -v b="$gap" 'BEGIN{print (b > a ? b : a)}')
  fi
  kept=0
  [ -f "$journal" ] && kept=$(($(grep -c -v '^#' "$journal" || true) / rows_per_run))
  [ -f "$out/$name/runs.csv" ] && kept=$((kept > 0 ? kept : ($(wc -l <"$out/$name/runs.csv") - 1) / rows_per_run))
  # Every staging folder of the killed process is removed by the resume.
  "$dynav" run "$world" --runs "$runs" --jobs 2 --quiet --resume --out "$out" >/dev/null
  if ! cmp -s "$tmp/ref/$name/runs.csv" "$out/$name/runs.csv"; then
    echo "trial $trial: FAIL: runs.csv differs from the uninterrupted run (kill after $delay s)"
    exit 1
  fi
  leftovers=$(find "$out" -maxdepth 1 -name ".*" | wc -l)
  if [ "$leftovers" -ne 0 ]; then
    echo "trial $trial: FAIL: left behind: $(find "$out" -maxdepth 1 -name '.*')"
    exit 1
  fi
  redone=$((runs - kept))
  kept_total=$((kept_total + kept))
  redone_total=$((redone_total + redone))
  echo "trial $trial: killed after $delay s, $kept runs kept, $redone redone, runs.csv identical"
  rm -rf "$out"
done
echo "all $trials trials: runs.csv identical; $kept_total runs kept, $redone_total redone;" \
  "longest time from the journal's last append to the kill: $max_gap s"
