#!/usr/bin/env bash
# Installs the Release build into build/install-test, builds the out-of-tree
# planner plugin of examples/greedy_planner against that prefix with
# find_package(dynav CONFIG) (dynav::plugin), and runs it through the
# installed dynav (--plugin) and the installed Python module (load_plugin).
set -euo pipefail
cd "$(dirname "$0")/.."
prefix=build/install-test
rm -rf "$prefix" build/example-greedy build/example-greedy-out
cmake --install build --prefix "$prefix" >/dev/null
cmake -S examples/greedy_planner -B build/example-greedy -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$PWD/$prefix" >/dev/null
cmake --build build/example-greedy -j"$(nproc)" >/dev/null
plugin=build/example-greedy/greedy.so
"$prefix/bin/dynav" run --plugin "$plugin" examples/greedy_planner/greedy.yaml --runs 5 -q \
  --out build/example-greedy-out
# Every planner, the plugin's included, played all 5 runs.
for name in A B G; do
  n=$(grep -c "^greedy-table1,$name," build/example-greedy-out/greedy-table1/runs.csv || true)
  [ "$n" = 5 ] || { echo "install test: $n runs of planner $name, not 5" >&2; exit 1; }
done
echo "plugin: A, B and G played 5 runs each through the installed dynav --plugin"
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
assert dynav.load_plugin(sys.argv[2]) == ['greedy']
records = dynav.run(dynav.load_world('examples/greedy_planner/greedy.yaml'), 'G', runs=2)
assert len(records) == 2, records
print('python: dynav imported from', dynav.__file__, 'and ran the greedy plugin')" "$PWD/$prefix/$site" "$plugin"
fi
