#!/usr/bin/env bash
# The million-case check of the unicycle's exact sweeps (docs/MODEL.md,
# "Continuous robots"): tests/swept_arc_test.cc's dense-sampling tests with
# DYNAV_ARC_CASES random cases (default 1,000,000 against moving disks, a
# tenth of that against random static cells). Usage: scripts/check_swept_arc.sh [BUILD_DIR] [CASES]
set -euo pipefail
build=${1:-build}
cases=${2:-1000000}
DYNAV_ARC_CASES=$cases exec "$build/tests/dynav_tests" --gtest_filter='SweptArcTest.*DenseSampling'
