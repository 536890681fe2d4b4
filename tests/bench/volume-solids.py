#!/usr/bin/env python3
"""Writes a CT and a label map (MetaImage, 3 mm voxels) of seven solids of known volume, to
compare mesh volumes with marching cubes and with the solids' own (docs/method.md, "Volume
against marching cubes, on thin pieces"). Needs python3-numpy. Usage:

    tests/bench/volume-solids.py OUT_DIR
    fragmesh-cli mesh OUT_DIR/solids_ct.mha --labels OUT_DIR/solids_labels.mha \
        --out DIR --report r.json --compare-mc

A voxel is bone when its centre is inside the solid. Prints each label's solid, its analytic
volume and its voxels' volume.
"""
import math
import os
import sys

import numpy as np

SPACING = 3.0
SIZE = (140, 70, 50)  # x, y, z voxels


def rotate_x(x, y, z, degrees):
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    return x, c * y - s * z, s * y + c * z


def ring(x, y, z, centre, tilt, major, minor):
    """A torus of radii major, minor (mm) round centre, its plane tilted about x."""
    px, py, pz = rotate_x(x - centre[0], y - centre[1], z - centre[2], tilt)
    inside = (np.sqrt(px**2 + py**2) - major) ** 2 + pz**2 < minor**2
    return inside, 2 * math.pi**2 * major * minor**2, f"ring R {major} r {minor} tilt {tilt}"


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "."
    os.makedirs(out, exist_ok=True)
    axes = [(np.arange(n) + 0.5) * SPACING for n in SIZE]
    z, y, x = np.meshgrid(axes[2], axes[1], axes[0], indexing="ij")
    solids = [
        ring(x, y, z, (50, 50, 75), 35, 30, 6),
        ring(x, y, z, (150, 50, 75), 60, 25, 4.5),
        ring(x, y, z, (250, 50, 75), 80, 30, 4.5),
        ring(x, y, z, (350, 50, 75), 90, 30, 4.5),
        ring(x, y, z, (50, 160, 75), 90, 30, 6),
    ]
    ellipsoid = ((x - 260) / 20) ** 2 + ((y - 160) / 15) ** 2 + ((z - 75) / 4.5) ** 2 < 1
    solids.append((ellipsoid, 4 / 3 * math.pi * 20 * 15 * 4.5, "flat ellipsoid 20 x 15 x 4.5"))
    sphere = (x - 360) ** 2 + (y - 160) ** 2 + (z - 75) ** 2 < 12**2
    solids.append((sphere, 4 / 3 * math.pi * 12**3, "sphere r 12"))
    labels = np.zeros(z.shape, np.uint16)
    for label, (inside, volume, name) in enumerate(solids, start=1):
        labels[inside] = label
        print(f"{label}  {name:32s} analytic {volume:8.0f} mm3  voxels {inside.sum() * SPACING**3:8.0f} mm3")
    ct = np.where(labels > 0, 1000, -1000).astype(np.int16)
    for name, data, kind in (("solids_ct.mha", ct, "MET_SHORT"), ("solids_labels.mha", labels, "MET_USHORT")):
        header = (
            "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
            f"Offset = 0 0 0\nElementSpacing = {SPACING} {SPACING} {SPACING}\n"
            f"DimSize = {SIZE[0]} {SIZE[1]} {SIZE[2]}\nElementType = {kind}\nElementDataFile = LOCAL\n"
        )
        with open(os.path.join(out, name), "wb") as f:
            f.write(header.encode() + data.tobytes())


if __name__ == "__main__":
    main()
