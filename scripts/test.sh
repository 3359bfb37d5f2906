#!/usr/bin/env bash
# Builds dynav and runs the whole test suite (what .ci/run calls):
#   1. Release build and suite (./build, gcc), including the pinned runs.csv
#      digests (scripts/runs_digests.sh); the installed package with the
#      example plugin, the Python module's pytest; the dynav program built
#      without the renderer (./build-norender); report.html in headless
#      Chromium, and a sweep run by GNU parallel and by a one-node Slurm
#      cluster;
#   2. a clang Release build of the dynav program alone (./build-clang), whose
#      runs.csv must equal gcc's byte for byte (scripts/compare_compilers.sh);
#   3. the suite under AddressSanitizer and UndefinedBehaviorSanitizer
#      (./build-asan);
#   4. the dynav program under ThreadSanitizer (./build-tsan), running every
#      command that runs a batch on two workers;
#   5. each fuzzer for DYNAV_FUZZ_SECONDS (default 30).
# DYNAV_TEST_QUICK=1 stops after step 1. See docs/ROBUSTNESS.md and
# docs/REPRODUCIBILITY.md.
set -euo pipefail
cd "$(dirname "$0")/.."
# Each step's wall time, so a slow CI run says where its minutes went.
step_start=$SECONDS
step_done() { echo "== $1: $((SECONDS - step_start)) s (total ${SECONDS} s)"; step_start=$SECONDS; }
bash scripts/install_deps.sh
bash scripts/build.sh
step_done "Release build"
ctest --test-dir build --output-on-failure -j"$(nproc)"
step_done "Release suite"

# --- install, plugin and Python (issue 14): the installed CMake package builds
# the out-of-tree planner of examples/greedy_planner, which runs a paper world.
bash scripts/install_test.sh
# The Python module's contract (tests/python), when the module was built.
if compgen -G "build/python/dynav/_core*.so" >/dev/null; then
  PYTHONPATH=build/python /usr/bin/python3 -m pytest -q -p no:cacheprovider tests/python
fi
step_done "install, plugin and Python"
# Worlds at the ends of the accepted ranges with every planner type: the
# first 8 of the 200-world sweep of docs/ROBUSTNESS.md ("Edge worlds").
python3 scripts/edge_worlds.py build/dynav 8 11 "$(mktemp -d)" 2>/dev/null
step_done "edge worlds"
# --- end install and plugin
# --- sweeps (issue 16): report.html in headless Chromium, and a real
# single-node Slurm cluster running `dynav sweep --slurm` (docs/SWEEPS.md).
bash tests/report/report_browser_test.sh build
bash tests/cluster/parallel_sweep_test.sh build
bash tests/cluster/slurm_sweep_test.sh build
step_done "browser, GNU parallel and Slurm"
# --- end sweeps
if [ "${DYNAV_TEST_QUICK:-0}" = 1 ]; then
  exit 0
fi

bash scripts/compare_compilers.sh 200
step_done "gcc vs clang"

# The options apply to the build as well: gtest_discover_tests runs the tests.
source .ci/sanitizer_env.sh
# -O1 -g1 keeps stack traces readable (file and line) and compiles faster;
# the sanitizer builds skip the benchmarks.
# The sanitized suite leaves out the longest tests, which repeat one code
# path over many runs, while the same code runs under the sanitizers in the
# shorter tests of the same families, and the Release suite runs them all:
# - five whole-process tests of folders and journals (a paper over an
#   earlier one, a failure at each write phase, shards merged and resumed,
#   a killed sweep, an interrupted run), whose commands' code runs in
#   PaperCommandTest, OutputFailure, SweepCommand and ResumeTest;
# - five property sweeps over hundreds of runs (walls, the oracle's bound,
#   energy on maps, one world of the pairing family, the pinned digests),
#   whose physics, planners and collision code every SimulationTest,
#   PairingTest and MapWorldTest run covers;
# - the lattice at extreme limits (25 s under ASan, 2026-12-18), whose
#   search code the other StateLatticeTest cases run.
# The first five were a third of the sanitized suite's minutes; the other
# five took 182 of the remaining 639 s of test time (build-asan's
# Testing/Temporary/CTestCostData.txt, 2026-12-17).
sanitized_skip_tests=(
  'OutputFailure\.PaperKeepsTheEarlierReportThroughAFailureAtEachPhase'
  'SweepCommand\.ShardsMergeAndResumeGiveTheUnshardedSweep'
  'PaperCommandTest\.APaperOfAnotherSeedOverAnEarlierOneKeepsNoneOfItsFigures'
  'SweepCommand\.AKilledSweepResumesFromItsJournalsToTheUninterruptedFiles'
  'ResumeTest\.InterruptedThenResumedEqualsUninterrupted'
  'RobotWallsTest\.NoTickOverlapsStaticGeometryAndEveryContactIsACrash'
  'OracleBoundTest\.OracleLosesNoRunAndEveryFailureIsUnavoidable'
  'EnergyTest\.MapWorldsKeepTheirEnergyOverMaxTicks'
  'AcceptedRange/PairingTest\.EveryPlannerMeetsTheSameObstacles/2'
  'RunsDigests\.PaperWorldsAt50Runs'
  'StateLatticeTest\.ExtremeLimitsKeepTheLatticeSmall'
)
sanitized_skip="^($(IFS='|'; echo "${sanitized_skip_tests[*]}"))\$"
sanitized_build() {  # FOLDER SANITIZERS [CMAKE OPTIONS...]
  local folder="$1" sanitizers="$2"
  shift 2
  bash scripts/configure.sh "$folder" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
    -DDYNAV_SANITIZE="$sanitizers" -DDYNAV_BUILD_BENCH=OFF "$@"
  cmake --build "$folder" -j"$(nproc)"
  ctest --test-dir "$folder" --output-on-failure -j"$(nproc)" -E "$sanitized_skip"
  step_done "$sanitizers build and suite"
}
sanitized_build build-asan address,undefined
# ThreadSanitizer finds races between threads only, and the only threads are
# RunBatch's workers (and the Ctrl-C flag they poll): so the TSan build is the
# dynav program alone, driven through every command that runs a batch on two
# workers, rather than the whole single-threaded suite again.
bash scripts/configure.sh build-tsan -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
  -DDYNAV_SANITIZE=thread -DDYNAV_BUILD_TESTS=OFF -DDYNAV_BUILD_BENCH=OFF
cmake --build build-tsan -j"$(nproc)" --target dynav
tsan_out="$(mktemp -d)"
tsan() { build-tsan/dynav "$@" --jobs 2 --quiet >/dev/null; }
tsan run worlds/paper/table2-fast-obstacles.yaml --runs 16 --trace --out "$tsan_out/run"
tsan paper --runs 3 --no-figures --out "$tsan_out/paper"
tsan sweep worlds/paper/table1-sparse.yaml --vary obstacles.count=2,6 --runs 4 --no-plots --out "$tsan_out/sweep"
# Ctrl-C while the workers run (exit 130; 0 if the batch beat the signal),
# then --resume.
status=0
timeout --preserve-status -s INT 3 build-tsan/dynav run worlds/paper/table3-fast-robot.yaml \
  --planners A,B --runs 400 --jobs 2 --quiet --out "$tsan_out/resume" >/dev/null 2>&1 || status=$?
[ "$status" = 0 ] || [ "$status" = 130 ] || { echo "TSan: interrupted run exited $status" >&2; exit 1; }
tsan run worlds/paper/table3-fast-robot.yaml --planners A,B --runs 400 --resume --out "$tsan_out/resume"
rm -rf "$tsan_out"
echo "ThreadSanitizer: run --trace, paper, sweep and an interrupted, resumed run on 2 workers: clean"
step_done "ThreadSanitizer"

bash scripts/fuzz.sh "${DYNAV_FUZZ_SECONDS:-30}"
step_done "fuzzers"
