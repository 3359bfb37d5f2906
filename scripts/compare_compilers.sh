#!/usr/bin/env bash
# gcc and clang must give the same runs.csv, byte for byte: builds the dynav
# program alone with clang in ./build-clang (Release; only the program, to
# keep it short), runs the four paper worlds at RUNS runs
# (default 200) with it and with ./build/dynav (gcc, scripts/build.sh), and
# compares. Exits 1 on any difference. See docs/REPRODUCIBILITY.md.
#
# The clang build is also the build without the renderer
# (-DDYNAV_BUILD_RENDER=OFF, issue 22): it configures, the program builds,
# refuses `render` in one line, writes a paper without figures, keeps the
# pinned digests, and the layers' include roots hold (the tests of those
# families need only the program). runs.csv does not depend on the option:
# `dynav run` draws nothing.
set -euo pipefail
cd "$(dirname "$0")/.."
runs="${1:-200}"

CXX=clang++ bash scripts/configure.sh build-clang -DCMAKE_BUILD_TYPE=Release -DDYNAV_BUILD_TESTS=ON \
  -DDYNAV_BUILD_BENCH=OFF -DDYNAV_BUILD_RENDER=OFF -DDYNAV_BUILD_PYTHON=OFF
cmake --build build-clang -j"$(nproc)" --target dynav
ctest --test-dir build-clang --output-on-failure -j"$(nproc)" -R '^(NoRender|RunsDigests|Layers)\.'


compiler() { sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$1/CMakeCache.txt"; }
gcc_cxx="$(compiler build)"
clang_cxx="$(compiler build-clang)"
if [ "$gcc_cxx" = "$clang_cxx" ]; then
  echo "build/ and build-clang/ use the same compiler ($gcc_cxx): nothing to compare" >&2
  exit 1
fi

out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
for build in build build-clang; do
  "$build/dynav" run worlds/paper/*.yaml --runs "$runs" --jobs "$(nproc)" --quiet --out "$out/$build" >/dev/null
done
status=0
for world in worlds/paper/*.yaml; do
  name="$(basename "$world" .yaml)"
  if cmp "$out/build/$name/runs.csv" "$out/build-clang/$name/runs.csv"; then
    echo "same runs.csv from $gcc_cxx and $clang_cxx: $name, $runs runs, sha256 $(sha256sum <"$out/build/$name/runs.csv" | cut -c1-16)..."
  else
    status=1
  fi
done
exit "$status"
