#!/usr/bin/env bash
# Installs the Debian 12 packages dynav builds against, when any is missing.
set -euo pipefail
packages=(cmake g++ make ninja-build pkg-config
          libbox2d-dev libeigen3-dev libyaml-cpp-dev libcli11-dev
          libosmesa6-dev libpng-dev libgif-dev libfreetype-dev fonts-dejavu-core
          libgtest-dev libbenchmark-dev libboost-graph-dev
          libnanoflann-dev           # the k-d tree of ORCA's neighbours (header-only)
          libssl-dev nlohmann-json3-dev  # manifests: SHA-256, reading them back
          pybind11-dev python3-dev python3-numpy python3-pytest python3-hypothesis  # the Python module and its tests
          python3-matplotlib chromium  # dynav sweep's plots; the report.html browser test
          slurm-wlm munge parallel   # the single-node Slurm test; GNU parallel (docs/CLUSTER.md)
          libtsan2                   # ThreadSanitizer's runtime for gcc: build-tsan
          clang libclang-rt-14-dev)  # clang and its runtime: fuzz.sh, compare_compilers.sh
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "installing: ${missing[*]}" >&2
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq || true
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
