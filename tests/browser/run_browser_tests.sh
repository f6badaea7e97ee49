#!/usr/bin/env bash
# The replay page in a real browser (CTest label "browser"): needs node and Debian's chromium.
# Usage: run_browser_tests.sh CLI EXAMPLE OUT_DIR. Exit 77 (CTest: skipped) when a tool is
# missing, with the reason.
set -euo pipefail
cli=$1 example=$2 out=$3
here=$(cd "$(dirname "$0")" && pwd)
chromium=${LINECREW_CHROMIUM:-/usr/bin/chromium}
if ! command -v node > /dev/null; then
  echo "SKIPPED: node is not installed (apt-get install nodejs)"; exit 77
fi
if [ ! -x "$chromium" ]; then
  echo "SKIPPED: no chromium at $chromium (apt-get install chromium, or set LINECREW_CHROMIUM)"; exit 77
fi
if [ ! -x "$cli" ] || [ ! -x "$example" ]; then
  echo "SKIPPED: needs the linecrew CLI and the powerline_mission example built"; exit 77
fi
mkdir -p "$out"
export LINECREW_CLI=$cli LINECREW_EXAMPLE=$example LINECREW_BROWSER_OUT=$out LINECREW_CHROMIUM=$chromium
exec node --test --test-reporter=spec "$here/viewer.test.mjs"
