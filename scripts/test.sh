#!/usr/bin/env bash
# Sets everything up and runs the whole test suite (see README).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh build
ctest --test-dir build --output-on-failure -j "$(nproc)"
