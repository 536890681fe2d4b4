#!/usr/bin/env bash
# Installs what FragMesh needs, builds it, and runs the main job on the embedded default input
# (a synthetic patella phantom the project generates): the viewer when a display is present,
# otherwise the headless pipeline, which writes its outputs and report to out/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
build=${FRAGMESH_BUILD_DIR:-$root/build/release}
out=$root/out
mkdir -p "$out"
if [ -n "${DISPLAY:-}" ] && [ -x "$build/app/gui/fragmesh" ]; then
  exec "$build/app/gui/fragmesh" phantom:patella
fi
cli=$build/app/cli/fragmesh-cli
echo "== fragmesh-cli info phantom:patella"
"$cli" info phantom:patella
echo "== fragmesh-cli contours phantom:patella --out $out/patella-contours.json"
"$cli" contours phantom:patella --out "$out/patella-contours.json"
if "$cli" mesh --help >/dev/null 2>&1; then
  echo "== fragmesh-cli mesh phantom:patella --out $out --report $out/patella-report.json --compare-mc"
  "$cli" mesh phantom:patella --out "$out" --report "$out/patella-report.json" --compare-mc
fi
echo "outputs in $out"
