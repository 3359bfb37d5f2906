#!/usr/bin/env bash
# A dynav built with -DDYNAV_BUILD_RENDER=OFF: `dynav render` is one line,
# exit 2, naming the build option; `dynav paper` writes its tables and
# report without figures, as with --no-figures.
#   bash tests/no_render_test.sh DYNAV
set -euo pipefail
dynav="$1"
root="$(cd "$(dirname "$0")/.." && pwd)"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "no-render test: $*" >&2; exit 1; }

set +e
"$dynav" render "$root/worlds/paper/table1-sparse.yaml" --out "$work/render" > /dev/null 2> "$work/stderr.txt"
status=$?
set -e
[ "$status" -eq 2 ] || fail "dynav render exited $status, not 2"
grep -q "DYNAV_BUILD_RENDER=OFF" "$work/stderr.txt" || fail "the error does not name the option: $(cat "$work/stderr.txt")"
[ "$(wc -l < "$work/stderr.txt")" -eq 1 ] || fail "more than one error line: $(cat "$work/stderr.txt")"
[ ! -e "$work/render" ] || fail "a failed render wrote its folder"

"$dynav" paper --worlds "$root/worlds/paper" --runs 2 --jobs 2 --quiet --out "$work/paper" > /dev/null ||
  fail "dynav paper --runs 2 failed"
for file in index.md report.html table1-sparse/runs.csv table4-dense/summary.md; do
  [ -s "$work/paper/$file" ] || fail "$file is missing"
done
! compgen -G "$work/paper/*/figures" > /dev/null || fail "a dynav without its renderer drew figures"
echo "no-render test: render refused in one line, paper wrote its tables without figures"
