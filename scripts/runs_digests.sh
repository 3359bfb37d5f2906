#!/usr/bin/env bash
# Pins the numbers: the SHA-256 of runs.csv for two paper worlds at 50 runs,
# kept in tests/data/runs_digests.sha256 (see docs/REPRODUCIBILITY.md).
#
#   bash scripts/runs_digests.sh check [DYNAV]   # what CI runs (a ctest)
#   bash scripts/runs_digests.sh update          # after a deliberate model change
#
# check exits 1 when a digest differs. update builds ./build first and
# rewrites the file; commit it with the change that moved the numbers.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
mode="${1:-}"
dynav="${2:-$root/build/dynav}"
digests="$root/tests/data/runs_digests.sha256"
worlds=(table1-sparse table4-dense)
runs=50

case "$mode" in
  check | update) ;;
  *) echo "usage: $0 check [DYNAV] | update" >&2; exit 2 ;;
esac
if [ "$mode" = update ] && [ $# -lt 2 ]; then
  bash "$root/scripts/build.sh"
fi

out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
paths=()
for w in "${worlds[@]}"; do paths+=("$root/worlds/paper/$w.yaml"); done
# Two jobs: the rows must not depend on the thread count either.
"$dynav" run "${paths[@]}" --runs "$runs" --jobs 2 --quiet --out "$out" >/dev/null

cd "$out"
if [ "$mode" = update ]; then
  {
    echo "# sha256sum of runs.csv: dynav run worlds/paper/{$(IFS=,; echo "${worlds[*]}")}.yaml --runs $runs"
    echo "# Regenerate with: bash scripts/runs_digests.sh update"
    for w in "${worlds[@]}"; do sha256sum "$w/runs.csv"; done
  } >"$digests"
  echo "wrote $digests:"
  grep -v '^#' "$digests"
  exit 0
fi
if ! grep -v '^#' "$digests" | sha256sum --check --strict; then
  echo "runs.csv moved. If the change was meant to move the numbers, run" >&2
  echo "  bash scripts/runs_digests.sh update" >&2
  echo "and commit tests/data/runs_digests.sha256 (and refresh the figures in README.md and docs/CALIBRATION.md)." >&2
  exit 1
fi
