#!/usr/bin/env bash
# The meshing engine (geometry, phantom, mesh, tetra-tree, patches, sewing: no ITK, VTK or Qt) and
# its unit tests built with AddressSanitizer + UndefinedBehaviorSanitizer in build/asan, then run.
# Any finding fails the run (-fno-sanitize-recover, halt_on_error). Optimised (RelWithDebInfo) so
# the brute-force invariant checks of the tests finish in minutes.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${FRAGMESH_ASAN_DIR:-$root/build/asan}
jobs=${FRAGMESH_JOBS:-$(nproc)}
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFRAGMESH_BUILD_IMAGING=OFF \
  -DFRAGMESH_BUILD_GUI=OFF -DFRAGMESH_BUILD_BENCHMARKS=OFF -DFRAGMESH_SANITIZER=address,undefined
cmake --build "$build" -j "$jobs"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir "$build" --output-on-failure -j 2 --timeout 900
