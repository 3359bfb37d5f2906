#!/usr/bin/env bash
# The main job: build, then reproduce the paper's four scenarios (Tables I-IV)
# and print their summaries. Outputs go to ./out (or the folder given).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
out="${1:-out}"
./build/dynav run worlds/paper/*.yaml --out "$out"
