#!/usr/bin/env bash
# Runs fragmesh-cli bench on the phantoms and the real pelvis CTs and writes one JSON per input to
# OUT (default build/bench). Timings are ratios measured in one run against VTK's discrete flying
# edges on the same masks; nothing here is asserted. Usage: tests/bench/run-benchmarks.sh [OUT]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
cli=${FRAGMESH_CLI:-$root/build/release/app/cli/fragmesh-cli}
out=${1:-$root/build/bench}
data=${FRAGMESH_DATA_DIR:-$root/../shared/data}
mkdir -p "$out"
bench() {  # name, args...
  local name=$1; shift
  echo "== $name: fragmesh-cli bench $*"
  "$cli" bench "$@" --json "$out/$name.json"
}
bench patella phantom:patella
bench condyle phantom:condyle
bench mixed phantom:mixed
# Scaling: the patella phantom at finer and finer grids (more contour points per fragment).
for s in 1.0 0.5 0.3 0.2; do
  n=$(python3 -c "print(int(round(90/$s)))"); m=$(python3 -c "print(int(round(45/$s)))")
  "$cli" phantom --kind patella --size "$n" "$n" "$m" --spacing "$s" "$s" "$s" --out "$out/patella-$s.nii.gz" >/dev/null
  bench "scaling-$s" "$out/patella-$s.nii.gz" --threads 1
done
# Scaling to 1 M points: in-plane spacing kept at 0.2 mm (about 316 points per slice), slices
# thinned, so the voxel count grows with the points (the isotropic series above grows as their
# square). The 1 M-point volume is 450 x 450 x 3164 (2.4 GiB as float; about 5 GiB peak).
for m in 225 450 791 1582 3164; do
  sz=$(python3 -c "print(round(45/$m, 5))")
  "$cli" phantom --kind patella --size 450 450 "$m" --spacing 0.2 0.2 "$sz" --out "$out/thin-$m.nii" >/dev/null
  bench "scaling-thin-$m" "$out/thin-$m.nii" --threads 1
  rm -f "$out/thin-$m.nii"
done
if [ -d "$data/pelvis-fracture" ]; then
  for c in 001 002; do
    bench "pelvis-$c" "$data/pelvis-fracture/${c}_ct.nii.gz" --labels "$data/pelvis-fracture/${c}_labels.nii.gz"
  done
  bench pelvis-001-label13 "$data/pelvis-fracture/001_ct.nii.gz" --labels "$data/pelvis-fracture/001_labels.nii.gz" --label 13
fi
