#!/usr/bin/env python3
"""How much of each piece's volume gap to marching cubes is the slices' diagonal joins
(docs/method.md, "Volume against marching cubes, on thin pieces"). Needs python3-numpy and
python3-scipy. Usage:

    fragmesh-cli segment CT --out labels.mha
    fragmesh-cli mesh CT --labels labels.mha --out DIR --report r.json --compare-mc
    tests/bench/volume-saddles.py labels.mha r.json [MIN_MM3]

Our contours join a slice's diagonal neighbours (8-connected, as the pieces are): where two
voxels of a 2 x 2 block touch only at a corner, the contour bridges the corner and bounds half a
voxel's section more than marching cubes, which keeps them apart (the test
Pipeline.ADiagonalJoinInASliceHoldsHalfAVoxelMoreThanMarchingCubes). For each piece of at least
MIN_MM3 (default 1000) the script counts those blocks on the slice-filled mask, as the outer
comparison's marching cubes sees it, and prints our volume against marching cubes' with and
without half a voxel per block.
"""
import json
import sys
import zlib

import numpy as np
from scipy import ndimage

TYPES = {"MET_UCHAR": np.uint8, "MET_USHORT": np.uint16, "MET_SHORT": np.int16, "MET_UINT": np.uint32}


def read_metaimage(path):
    """The voxels (z, y, x) and spacing (x, y, z) of a one-file MetaImage, compressed or not."""
    with open(path, "rb") as f:
        raw = f.read()
    header, at = {}, 0
    while True:
        end = raw.index(b"\n", at)
        key, _, value = raw[at:end].decode().partition(" = ")
        header[key.strip()] = value.strip()
        at = end + 1
        if key.strip() == "ElementDataFile":
            break
    if header["ElementDataFile"] != "LOCAL":
        sys.exit(f"{path}: only one-file MetaImage (ElementDataFile = LOCAL) is read")
    data = raw[at:]
    if header.get("CompressedData") == "True":
        data = zlib.decompress(data)
    size = [int(v) for v in header["DimSize"].split()]
    kind = np.dtype(TYPES[header["ElementType"]])
    kind = kind.newbyteorder(">" if header.get("BinaryDataByteOrderMSB") == "True" else "<")
    voxels = np.frombuffer(data, kind).reshape(size[::-1])
    return voxels, [float(v) for v in header["ElementSpacing"].split()]


def diagonal_blocks(mask):
    """2 x 2 blocks of one slice with exactly two voxels set, at opposite corners."""
    a, b = mask[:, :-1, :-1], mask[:, 1:, 1:]
    c, d = mask[:, :-1, 1:], mask[:, 1:, :-1]
    return int(((a & b & ~c & ~d) | (c & d & ~a & ~b)).sum())


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    labels, spacing = read_metaimage(sys.argv[1])
    report = json.load(open(sys.argv[2]))
    min_mm3 = float(sys.argv[3]) if len(sys.argv) > 3 else 1000.0
    voxel_mm3 = spacing[0] * spacing[1] * spacing[2]
    pieces = {(p["label"], p["piece"]): p for p in report["pieces"] if "mc" in p}
    # A piece: 8-connected within a slice, face-connected between slices, largest first.
    structure = np.zeros((3, 3, 3), bool)
    structure[1] = True
    structure[0, 1, 1] = structure[2, 1, 1] = True
    print("label piece voxels  ours mm3    mc mm3  ours/mc  diagonal blocks  half a voxel each  (ours - that)/mc")
    for label in sorted(int(v) for v in np.unique(labels) if v != 0):
        components, count = ndimage.label(labels == label, structure=structure)
        sizes = np.bincount(components.ravel())[1:]
        for piece, index in enumerate(np.argsort(-sizes, kind="stable")):
            p = pieces.get((label, piece))
            if p is None or p["volume_mm3"] < min_mm3:
                continue
            if np.count_nonzero(sizes == sizes[index]) > 1:
                print(f"{label:5d} {piece:5d}  another piece of this label has as many voxels: not matched")
                continue
            mask = components == index + 1
            if int(mask.sum()) != p["voxels"]:
                print(f"{label:5d} {piece:5d}  not the report's piece ({mask.sum()} voxels, report {p['voxels']})")
                continue
            filled = np.stack([ndimage.binary_fill_holes(s) for s in mask])
            blocks = diagonal_blocks(filled)
            ours, mc = p["volume_mm3"], p["mc"]["outer"]["volume_mm3"]
            bridges = 0.5 * blocks * voxel_mm3
            print(
                f"{label:5d} {piece:5d} {p['voxels']:6d} {ours:10.0f} {mc:9.0f} {100 * (ours / mc - 1):+7.1f}% "
                f"{blocks:16d} {bridges:18.0f} {100 * ((ours - bridges) / mc - 1):+16.1f}%"
            )


if __name__ == "__main__":
    main()
