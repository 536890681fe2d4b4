#!/usr/bin/env bash
# Configures and builds the libFuzzer targets in build/fuzz with Debian's clang, libFuzzer,
# AddressSanitizer and UndefinedBehaviorSanitizer; asserts stay on (FRAGMESH_BUILD_FUZZERS).
# Not strict: clang warns where GCC (the strict CI build) does not, in code the fuzz build
# only instruments. No imaging stage: Debian's ITK headers refuse clang (see CMakeLists.txt here). Usage: tests/fuzz/build.sh [target...] (default: both fuzz targets).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${FRAGMESH_FUZZ_DIR:-$root/build/fuzz}
jobs=${FRAGMESH_JOBS:-2}
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFRAGMESH_BUILD_FUZZERS=ON -DFRAGMESH_SANITIZER=address,undefined \
  -DFRAGMESH_STRICT=OFF -DFRAGMESH_BUILD_IMAGING=OFF -DFRAGMESH_BUILD_GUI=OFF -DFRAGMESH_BUILD_TESTS=OFF \
  -DFRAGMESH_BUILD_BENCHMARKS=OFF
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_contours fuzz_workspace)
nice cmake --build "$build" -j "$jobs" --target "${targets[@]}"
