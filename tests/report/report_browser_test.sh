#!/usr/bin/env bash
# Opens the report.html of a small `dynav sweep` (with plots) and of a small
# `dynav paper` (with the Figs. 4-7 figures) in headless Chromium (Debian's
# chromium) and checks that each page rendered (its heading and tables are in
# the DOM after load), that every image decoded (the page's own load hook
# writes data-images="N of N" on <body>), and that the console logged nothing
# (chromium --enable-logging=stderr prints every console message and uncaught
# error as a CONSOLE line; the pages log none). Screenshots are kept in
# BUILD_DIR/report-screenshots/ to be looked at. docs/SWEEPS.md, "Browser test".
# usage: tests/report/report_browser_test.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
build="$(pwd)/${1:-build}"
dynav="$build/dynav"
command -v chromium >/dev/null || { echo "report_browser_test: FAIL: chromium is not installed (apt-get install chromium)"; exit 1; }
tmp="$(mktemp -d /tmp/dynav-report.XXXXXX)"
trap 'rm -rf "$tmp"' EXIT
shots="$build/report-screenshots"
mkdir -p "$shots"

# --no-sandbox: Chromium's sandbox refuses to run as root; the pages are our own.
browser() { timeout 60 chromium --headless --no-sandbox --disable-gpu --no-first-run --user-data-dir="$tmp/profile" "$@"; }

check_page() {  # NAME PAGE HEADING MIN_IMAGES HEIGHT
  local name="$1" page="$2" heading="$3"
  # One start of chromium does both: the DOM after load on stdout, the screenshot to a file.
  browser --enable-logging=stderr --v=0 --virtual-time-budget=5000 --window-size="1200,$5" --hide-scrollbars \
    --screenshot="$shots/$name.png" --dump-dom "file://$page" >"$tmp/$name.dom" 2>"$tmp/$name.log" ||
    { echo "report_browser_test: FAIL: chromium failed on $page"; exit 1; }
  [ -s "$shots/$name.png" ] || { echo "report_browser_test: FAIL: no screenshot of $name"; exit 1; }
  if grep -q 'CONSOLE' "$tmp/$name.log"; then
    echo "report_browser_test: FAIL: $name: the console logged:"; grep 'CONSOLE' "$tmp/$name.log"; exit 1
  fi
  grep -q "<h1>$heading" "$tmp/$name.dom" || { echo "report_browser_test: FAIL: $name: no <h1>$heading"; exit 1; }
  grep -q '<table>' "$tmp/$name.dom" || { echo "report_browser_test: FAIL: $name: no table"; exit 1; }
  local images
  images="$(grep -o 'data-images="[0-9]* of [0-9]*"' "$tmp/$name.dom" | head -n 1)"
  [[ "$images" =~ data-images=\"([0-9]+)\ of\ ([0-9]+)\" ]] ||
    { echo "report_browser_test: FAIL: $name: the load hook did not run"; exit 1; }
  local loaded="${BASH_REMATCH[1]}" total="${BASH_REMATCH[2]}"
  if [ "$total" -lt "$4" ] || [ "$loaded" != "$total" ]; then
    echo "report_browser_test: FAIL: $name: $loaded of $total images loaded (expected $4 or more)"; exit 1
  fi
  # A rendered page is not one flat colour: count the screenshot's colours.
  /usr/bin/python3 - "$shots/$name.png" <<'PY'
import sys
import matplotlib.image as mpimg
import numpy as np
pixels = mpimg.imread(sys.argv[1])
colours = len(np.unique(pixels.reshape(-1, pixels.shape[-1]), axis=0))
if pixels.shape[0] < 100 or colours < 50:
    sys.exit("report_browser_test: FAIL: %s looks blank (%d colours)" % (sys.argv[1], colours))
PY
  echo "report_browser_test: $name: rendered, $loaded of $total images loaded, no console message; $shots/$name.png"
}

"$dynav" sweep worlds/paper/table1-sparse.yaml --vary obstacles.count=1,5,10 --vary robot.max_speed=1,2 \
  --runs 6 --quiet --out "$tmp/sweep" >/dev/null
check_page sweep "$tmp/sweep/report.html" "Sweep of table1-sparse" 3 1600
"$dynav" paper --runs 4 --size 200 --quiet --out "$tmp/paper" >/dev/null
check_page paper "$tmp/paper/report.html" "" 4 4800  # any heading: index.md is issue 15's to change
