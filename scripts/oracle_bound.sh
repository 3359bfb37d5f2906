#!/usr/bin/env bash
# The oracle bound over thousands of dense and fast runs (issue 21):
#   bash scripts/oracle_bound.sh [RUNS_PER_CELL] [ARRIVAL_EVERY]
# plays RUNS_PER_CELL runs (default 334: 5010 in all) of each of the 15
# cells of tests/oracle_bound_test.cc (20 to 60 obstacles at speeds 2 to 4;
# radius 5.5 up to 40 obstacles, then 3) on every core, checks that O loses no run to A, B or C and
# that the independent search confirms every run O fails (and, on one run in
# ARRIVAL_EVERY (default 10) that O reached, that no earlier arrival
# exists), and writes the table to docs/calibration/oracle_bound.md. Needs a
# Release build in ./build (scripts/build.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
runs="${1:-334}"
every="${2:-10}"
report="docs/calibration/oracle_bound.md"
start=$SECONDS
DYNAV_ORACLE_BOUND_RUNS="$runs" DYNAV_ORACLE_BOUND_ARRIVAL_EVERY="$every" \
  DYNAV_ORACLE_BOUND_REPORT="$PWD/$report.tmp" \
  build/tests/dynav_tests --gtest_filter='OracleBoundTest.*'
mv "$report.tmp" "$report"
echo "wrote $report ($((SECONDS - start)) s)"
