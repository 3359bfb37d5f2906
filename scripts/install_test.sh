#!/usr/bin/env bash
# Installs the Release build into build/install-test, builds the out-of-tree
# planner plugin of examples/greedy_planner against that prefix with
# find_package(dynav CONFIG), and runs it on a paper world.
set -euo pipefail
cd "$(dirname "$0")/.."
prefix=build/install-test
rm -rf "$prefix" build/example-greedy
cmake --install build --prefix "$prefix" >/dev/null
cmake -S examples/greedy_planner -B build/example-greedy -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$PWD/$prefix" >/dev/null
cmake --build build/example-greedy -j"$(nproc)" >/dev/null
out=$(build/example-greedy/greedy_planner worlds/paper/table1-sparse.yaml 5)
echo "$out"
# Every planner, the plugin's included, played all 5 runs.
for name in A B greedy; do
  grep -Eq "^$name: 5 runs, [0-5] reached, [0-5] crashed$" <<<"$out" ||
    { echo "install test: no 5 runs of planner $name" >&2; exit 1; }
done
# The Python package, when built: installed where the target Python looks
# under the prefix (sysconfig's platlib, e.g. lib/python3.11/dist-packages,
# which Debian's python3 searches under /usr/local), and importable there.
if compgen -G "build/python/dynav/_core*.so" >/dev/null; then
  site=$(/usr/bin/python3 -c "import os, sysconfig; print(os.path.relpath(sysconfig.get_path('platlib'), sysconfig.get_path('data')))")
  /usr/bin/python3 -c "import sys, sysconfig; assert sysconfig.get_path('platlib') in sys.path" ||
    { echo "install test: python3 does not search its own platlib" >&2; exit 1; }
  [ -f "$prefix/$site/dynav/__init__.py" ] || { echo "install test: no dynav in $prefix/$site" >&2; exit 1; }
  PYTHONPATH="$PWD/$prefix/$site" /usr/bin/python3 -c "
import sys, dynav
assert dynav.__file__.startswith(sys.argv[1]), dynav.__file__
env = dynav.Env(dynav.load_world('worlds/paper/table1-sparse.yaml'))
obs, info = env.reset(seed=0)
assert env.observation_space.contains(obs)
print('python: dynav imported from', dynav.__file__)" "$PWD/$prefix/$site"
fi
