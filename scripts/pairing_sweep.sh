#!/usr/bin/env bash
# The pairing invariant over more runs than the suite plays (issue 21):
#   bash scripts/pairing_sweep.sh [RUNS]
# adds runs 0..RUNS-1 (default 20) to every world of tests/pairing_test.cc
# and compares every obstacle sample of A, B, C and O bit for bit. Needs a
# Release build in ./build (scripts/build.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
DYNAV_PAIRING_RUNS="${1:-20}" build/tests/dynav_tests --gtest_filter='AcceptedRange/PairingTest.*'
