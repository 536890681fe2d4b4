#!/usr/bin/env bash
# Installs what FragMesh needs, builds it, and runs the whole test suite (unit, real-data on
# ../shared/data when present, GUI under Xvfb). CI runs exactly this.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
build=${FRAGMESH_BUILD_DIR:-$root/build/release}
# The viewer's tests need an X display; xvfb-run gives them one when none is set.
if [ -z "${DISPLAY:-}" ] && command -v xvfb-run >/dev/null; then
  exec xvfb-run -a -s '-screen 0 1280x1024x24 -noreset' ctest --test-dir "$build" --output-on-failure -j 2
fi
exec ctest --test-dir "$build" --output-on-failure -j 2
