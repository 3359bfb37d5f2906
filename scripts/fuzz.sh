#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan+UBSan) in ./build-fuzz and runs
# each for SECONDS (default 60). Exits non-zero on any finding: a crash, a
# sanitizer report, an exception other than InputError, a 5 s hang or 2 GB of
# memory. Reproducers land in build-fuzz/artifacts/; see docs/ROBUSTNESS.md.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
bash scripts/install_deps.sh
CXX=clang++ bash scripts/configure.sh build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DDYNAV_SANITIZE=address,undefined -DDYNAV_BUILD_FUZZERS=ON \
  -DDYNAV_BUILD_TESTS=OFF -DDYNAV_BUILD_BENCH=OFF -DDYNAV_BUILD_RENDER=OFF
cmake --build build-fuzz -j"$(nproc)" --target world_loader_fuzzer movingai_map_fuzzer
source .ci/sanitizer_env.sh
status=0
for target in world_loader_fuzzer:world movingai_map_fuzzer:map; do
  fuzzer="${target%%:*}"
  kind="${target##*:}"
  # New inputs go to the working corpus; the committed seeds stay as they are.
  work="build-fuzz/corpus/$kind"
  mkdir -p "$work" build-fuzz/artifacts
  log="build-fuzz/$fuzzer.log"
  echo "fuzzing $fuzzer for ${seconds}s (log: $log)"
  if ! "build-fuzz/fuzz/$fuzzer" "$work" "fuzz/corpus/$kind" -dict="fuzz/$kind.dict" \
      -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 \
      -artifact_prefix="build-fuzz/artifacts/$fuzzer-" -print_final_stats=1 >"$log" 2>&1; then
    echo "FINDING in $fuzzer:" >&2
    tail -n 40 "$log" >&2
    status=1
  else
    grep -E "^(stat::number_of_executed_units|stat::peak_rss_mb)" "$log" || true
  fi
done
exit "$status"
