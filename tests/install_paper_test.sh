#!/usr/bin/env bash
# dynav installed and run outside the source tree, as a new user would:
# `cmake --install` into a fresh prefix, then `dynav paper --runs 2` from an
# empty folder must find the installed paper worlds
# (PREFIX/share/dynav/worlds/paper, with paper_runs.csv) and write the whole
# report; a dynav that finds no paper worlds must say to give --worlds.
#   bash tests/install_paper_test.sh BUILD_DIR [figures|no-figures]
# (no-figures: a build without the renderer, whose paper draws none and
# whose package has no render.h.)
set -euo pipefail
build=$(cd "$1" && pwd)
figures="${2:-figures}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "install test: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$work/prefix" >/dev/null
prefix_dynav="$work/prefix/bin/dynav"
[ -f "$work/prefix/share/dynav/worlds/paper/paper_runs.csv" ] || fail "paper_runs.csv is not installed"

mkdir "$work/empty"
cd "$work/empty"
"$prefix_dynav" paper --runs 2 --jobs 2 --size 200 --quiet > stdout.txt 2> stderr.txt ||
  { cat stderr.txt >&2; fail "dynav paper --runs 2 failed in an empty folder"; }
for file in index.md report.html summary.json manifest.json table1-sparse/runs.csv table4-dense/summary.md; do
  [ -s "out/paper/$file" ] || fail "out/paper/$file is missing"
done
# The worlds it ran are the installed ones, and the paper's rows were found.
grep -q "$work/prefix/share/dynav/worlds/paper/table1-sparse.yaml" out/paper/manifest.json ||
  fail "the manifest names no installed world"
grep -q "The paper's published metrics:" stdout.txt || fail "paper_runs.csv was not read"
if [ "$figures" = figures ]; then
  ls out/paper/table1-sparse/figures/*.png >/dev/null 2>&1 || fail "no figures were drawn"
  [ -f "$work/prefix/include/dynav/render.h" ] || fail "render.h is not installed"
  grep -q "dynav::render" "$work/prefix/lib/cmake/dynav/dynavTargets.cmake" || fail "dynav::render is not exported"
else
  [ ! -e "$work/prefix/include/dynav/render.h" ] || fail "render.h is installed without the renderer"
fi
# Headers only the command line uses stay in src/.
[ ! -e "$work/prefix/include/dynav/report_files.h" ] || fail "report_files.h is installed"

# The program alone, without its share/ folder: one clear error naming --worlds.
mkdir -p "$work/alone/bin" "$work/empty2"
cp "$prefix_dynav" "$work/alone/bin/dynav"
cd "$work/empty2"
set +e
"$work/alone/bin/dynav" paper --runs 2 --quiet > /dev/null 2> stderr.txt
status=$?
set -e
[ "$status" -eq 2 ] || fail "a dynav without paper worlds exited $status, not 2"
grep -q -- "--worlds DIR" stderr.txt || fail "the error does not mention --worlds: $(cat stderr.txt)"
[ "$(wc -l < stderr.txt)" -eq 1 ] || fail "more than one error line: $(cat stderr.txt)"
[ ! -e out ] || fail "a failed paper wrote out/"
echo "install test: dynav paper --runs 2 ran from $work/prefix in an empty folder"
