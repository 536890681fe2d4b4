#!/usr/bin/env bash
# Fuzzes one target of build/fuzz (tests/fuzz/build.sh) for a while, niced, one worker process.
# Usage: tests/fuzz/run.sh TARGET [SECONDS] [libFuzzer flags...]
# New coverage goes to build/fuzz/corpus/TARGET (the committed seeds are read, never written);
# crashes, timeouts and OOMs to build/fuzz/crashes/TARGET, and fuzzing goes on after them
# (-fork=1 -ignore_crashes=1) so a 10-minute run reports every distinct finding.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${FRAGMESH_FUZZ_DIR:-$root/build/fuzz}
target=${1:?usage: run.sh TARGET [SECONDS] [libFuzzer flags...]}
seconds=${2:-600}
shift $(($# < 2 ? $# : 2))
corpus=$build/corpus/$target
crashes=$build/crashes/$target
mkdir -p "$corpus" "$crashes"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
dict=$root/tests/fuzz/$target.dict
[ -f "$dict" ] && set -- -dict="$dict" "$@"
cd "$build"
exec nice -n 10 "$build/tests/fuzz/$target" -max_total_time="$seconds" -fork=1 -ignore_crashes=1 \
  -ignore_timeouts=1 -ignore_ooms=1 -timeout=30 -rss_limit_mb=2048 -max_len=1024 \
  -artifact_prefix="$crashes/" -print_final_stats=1 "$@" "$corpus" "$root/tests/fuzz/corpus/$target"
