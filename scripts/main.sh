#!/usr/bin/env bash
# The main job: build, then reproduce the paper's four scenarios (Tables I-IV,
# 500 paired runs each, figures like Figs. 4-7) and print their summaries.
# Outputs go to ./out/paper (or the folder given); start with index.md.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh
out="${1:-out/paper}"
./build/dynav paper --out "$out"
