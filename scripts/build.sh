#!/usr/bin/env bash
# Configures and builds dynav in ./build (Release). Installs nothing: the
# Debian packages come from scripts/install_deps.sh, once (main.sh and
# test.sh run it first); a missing one stops cmake with its name.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/configure.sh build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
