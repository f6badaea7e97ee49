#!/usr/bin/env bash
# Sets everything up and runs the main demo (see README).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh build
mkdir -p out
if [ -x build/examples/powerline_mission ]; then
  (cd out && ../build/examples/powerline_mission)
else
  ./build/linecrew demo
fi
if [ -f out/powerline_mission.html ]; then
  echo "replay: open out/powerline_mission.html in a browser (one self-contained file)"
fi
