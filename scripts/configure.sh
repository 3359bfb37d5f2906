#!/usr/bin/env bash
# Configures a build folder the way every script here does:
#   bash scripts/configure.sh FOLDER [CMAKE OPTIONS...]
# A new folder gets the Ninja generator where ninja is installed (it starts
# compiling a target's files before the libraries it links are done, which
# keeps both cores busy); a folder configured earlier keeps its generator.
# Builds are unity builds (CMAKE_UNITY_BUILD: several .cc files compiled as
# one, so that the Box2D, Eigen, yaml-cpp and GoogleTest headers are parsed
# once per batch), which more than halves a clean build on two cores
# (docs/PERFORMANCE.md). Names in anonymous namespaces must therefore be
# unique within a target. DYNAV_UNITY=0 turns it off, for quick edit-compile
# cycles on one file.
set -euo pipefail
folder="$1"
shift
generator=()
if [ ! -f "$folder/CMakeCache.txt" ] && command -v ninja >/dev/null; then
  generator=(-G Ninja)
fi
unity=ON
[ "${DYNAV_UNITY:-1}" = 0 ] && unity=OFF
cmake -S . -B "$folder" "${generator[@]}" -DCMAKE_UNITY_BUILD="$unity" "$@" >/dev/null
