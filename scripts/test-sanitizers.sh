#!/usr/bin/env bash
# FragMesh's libraries (the meshing engine, imaging, pipeline, the marching-cubes comparison),
# fragmesh-cli and their tests built with AddressSanitizer + UndefinedBehaviorSanitizer in
# build/asan (FRAGMESH_ASAN_DIR), then run: the unit tests of every folder, the fuzz corpus
# replay, the CLI contract and the malformed-input suite (fragmesh-cli runs instrumented too),
# and the real-data tests (label realdata) on ../shared/data but two. The viewer (Qt) and the
# benchmarks are not built. Optimised (RelWithDebInfo) so the brute-force invariant checks finish
# in minutes.
#
# Left out: RealData.PelvisAutomaticFragments* (the automatic fragment separation of both whole
# pelvis CTs). Under the sanitizers they take 270-290 s each on 2 idle cores and ~580 s when the
# cores are shared with another build (December 2026, 0 findings either way): near the 900 s
# timeout, for ~5 min more of the stage. The same segmentation and separation code runs here on
# the phantoms (tests/imaging: Segmentation.*, RegionMerge.*) and on the abdomen CT. Measured on
# 2 idle cores, the whole stage took 22 min: configure and build 17, the 387 tests 5.
# Also left out: RealData/PelvisMeshSimplified.* (both pelves meshed again with the contour
# tolerance, 10 s each in release): the same engine runs here on both pelves at full resolution.
#
# Any finding fails the run: -fno-sanitize-recover and halt_on_error stop at the first report,
# leaks are checked at exit. A finding ends the process with exit code 86 (ASan, LSan) or 87
# (UBSan), never 1: the malformed-input suite expects fragmesh-cli to exit with 1 on bad input,
# and a leak on that path must not look like the expected failure.
#
# Debian's ITK, VTK and GDCM are not instrumented; the few reports inside ITK (its header code
# and two reader error paths) are suppressed by tests/sanitizers/*.supp, each cause with its
# reason. Our own code is never suppressed: fix it.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${FRAGMESH_ASAN_DIR:-$root/build/asan}
jobs=${FRAGMESH_JOBS:-$(nproc)}
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFRAGMESH_BUILD_IMAGING=ON \
  -DFRAGMESH_BUILD_GUI=OFF -DFRAGMESH_BUILD_BENCHMARKS=OFF -DFRAGMESH_SANITIZER=address,undefined
cmake --build "$build" -j "$jobs"
supp=$root/tests/sanitizers
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:exitcode=86
export LSAN_OPTIONS=suppressions=$supp/lsan.supp
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:exitcode=87:suppressions=$supp/ubsan.supp
ctest --test-dir "$build" --output-on-failure -j 2 --timeout 900 \
  -E '^RealData\.PelvisAutomaticFragments|^RealData/PelvisMeshSimplified\.'
