#!/usr/bin/env bash
# Installs the Debian packages linecrew needs (when missing), configures and builds it.
# Usage: scripts/setup.sh [BUILD_DIR] [extra cmake arguments...]
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:-build}
shift || true

packages=(build-essential cmake pkg-config libeigen3-dev nlohmann-json3-dev libgtest-dev libgmock-dev
          libbenchmark-dev libcli11-dev libtinyxml2-dev librsvg2-bin python3 python3-jsonschema
          cyclonedds-dev cyclonedds-tools)  # Cyclone DDS: the optional linecrew::dds target
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "linecrew: installing ${missing[*]}"
  as_root=()
  [ "$(id -u)" -eq 0 ] || as_root=(sudo)
  "${as_root[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DLINECREW_WERROR=ON "$@"
cmake --build "$build_dir" -j "$(nproc)"
