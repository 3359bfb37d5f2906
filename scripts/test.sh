#!/usr/bin/env bash
# Builds dynav and runs the whole test suite: in Release (./build), again
# under AddressSanitizer and UndefinedBehaviorSanitizer (./build-asan), then
# each fuzzer for DYNAV_FUZZ_SECONDS (default 30). DYNAV_TEST_QUICK=1 stops
# after the Release suite. See docs/ROBUSTNESS.md.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"

# --- install, plugin and Python (issue 14): the installed CMake package builds
# the out-of-tree planner of examples/greedy_planner, which runs a paper world.
bash scripts/install_test.sh
# The Python module's contract (tests/python), when the module was built.
if compgen -G "build/python/dynav*.so" >/dev/null; then
  PYTHONPATH=build/python /usr/bin/python3 -m pytest -q -p no:cacheprovider tests/python
fi
# --- end install and plugin
if [ "${DYNAV_TEST_QUICK:-0}" = 1 ]; then
  exit 0
fi

# The options apply to the build as well: gtest_discover_tests runs the tests.
source .ci/sanitizer_env.sh
# -O1 -g1 keeps stack traces readable (file and line) and compiles faster.
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
  -DDYNAV_SANITIZE=address,undefined -DDYNAV_BUILD_BENCH=OFF >/dev/null
cmake --build build-asan -j"$(nproc)"
ctest --test-dir build-asan --output-on-failure -j"$(nproc)"

bash scripts/fuzz.sh "${DYNAV_FUZZ_SECONDS:-30}"
