#!/usr/bin/env bash
# Configures and builds FragMesh into build/release (or $FRAGMESH_BUILD_DIR). Extra arguments go to
# CMake's configure step, e.g. -DFRAGMESH_BUILD_GUI=OFF.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${FRAGMESH_BUILD_DIR:-$root/build/release}
jobs=${FRAGMESH_JOBS:-$(nproc)}
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@"
cmake --build "$build" -j "$jobs"
