#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets into tests/fuzz/corpus/<target>/.

fuzz_contours seeds use the format of tests/fuzz/ContourInput.h: solids voxelized slice by slice
(bitmaps contoured by marching squares, as the imaging stage does), ellipse stacks, branching and
merging stacks, every grid frame, and the degenerate cases (duplicate and collinear points,
self-touching and zero-area loops, huge and non-finite coordinates, bad spacing).
fuzz_workspace seeds are workspace files as the viewer writes them, and near misses.

Deterministic: re-running it rewrites the same files. Usage: make_corpus.py [corpus folder]
"""
import json
import math
import pathlib
import struct
import sys

OUT = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parent / "corpus")

# Slice step codes of the op byte (bits 5-7).
STEP = {1: 0, 0: 1, 2: 2, -1: 3, 3: 4, -3: 5, 8: 6}


def i8(v):
    assert -128 <= v <= 127, v
    return v & 0xFF


def header(in_plane=0, slice_sp=0, direction=0, origin=0, flags=0, depth=0, leaf=0, gap=0,
           run=0, pair=0, finish=0, cluster=0):
    return bytes([in_plane | slice_sp << 4, direction | origin << 3, flags | depth << 5,
                  leaf | gap << 3 | run << 6, pair | finish << 3 | cluster << 6])


def op(kind, step=1, reverse=False, at=None):
    """at: an absolute slice (int16) instead of a step from the previous record's slice."""
    if at is not None:
        return bytes([kind | (8 if reverse else 0) | 7 << 5]) + struct.pack("<h", at)
    return bytes([kind | (8 if reverse else 0) | STEP[step] << 5])


def bitmap(pixels, x0=0, y0=0, step=1):
    """pixels: list of rows (strings of '#' and '.'), at most 16 x 16."""
    h, w = len(pixels), len(pixels[0])
    bits = [c == "#" for row in pixels for c in row]
    data = bytearray()
    for b in range(0, len(bits), 8):
        data.append(sum(1 << k for k, v in enumerate(bits[b:b + 8]) if v))
    return op(0, step) + bytes([w - 1, h - 1, i8(x0), i8(y0)]) + bytes(data)


def polygon(points, step=1, reverse=False):
    out = op(1, step, reverse) + bytes([len(points)])
    for i, j in points:
        out += bytes([i8(i), i8(j)])
    return out


def chain(x0, y0, steps, step=1):
    """steps: (direction 0..7, length in half-voxels 0..31)."""
    return op(2, step) + bytes([i8(x0), i8(y0), len(steps)]) + bytes(d | n << 3 for d, n in steps)


def raw(points, step=1):
    out = op(3, step) + bytes([len(points) - 3])
    for i, j in points:
        out += struct.pack("<dd", i, j)
    return out


def copy(dx=0, dy=0, step=1, at=None):
    return op(4, step, at=at) + bytes([i8(dx), i8(dy)])


def ellipse(cx, cy, rx, ry, n, step=1, reverse=False):
    return op(5, step, reverse) + bytes([i8(cx), i8(cy), rx, ry, n - 3])


def huge(exponent, points, step=1):
    out = op(6, step) + bytes([exponent, len(points)])
    for i, j in points:
        out += bytes([i8(i), i8(j)])
    return out


def extrude(count, dx=0, dy=0, step=1):
    return op(7, step) + bytes([count - 1, i8(dx), i8(dy)])


def sdf_bitmap(inside, w=16, h=16):
    return ["".join("#" if inside(i, j) else "." for i in range(w)) for j in range(h)]


def disk(r, cx=7.5, cy=7.5):
    return sdf_bitmap(lambda i, j: (i - cx) ** 2 + (j - cy) ** 2 <= r * r)


def voxelized(inside, slices, w=16, h=16):
    """A solid inside(i, j, k) voxelized on slices 0..slices-1, one bitmap record per slice."""
    out = b""
    for k in range(slices):
        rows = sdf_bitmap(lambda i, j: inside(i, j, k), w, h)
        if any("#" in r for r in rows):
            out += bitmap(rows)
        else:
            out += bitmap(["."], step=1)
    return out


def contour_seeds():
    s = {}
    d = header()
    s["cylinder"] = d + bitmap(disk(5)) + extrude(9)
    s["sphere"] = d + voxelized(lambda i, j, k: (i - 7.5) ** 2 + (j - 7.5) ** 2 + (k - 5) ** 2 * 1.6
                                <= 36, 11)
    def scale(k):
        return math.sqrt(max(0.0, 1 - (k / 6.5) ** 2))
    s["ellipsoid_stack"] = d + b"".join(
        ellipse(0, 0, max(2, int(40 * scale(k))), max(2, int(24 * scale(k))), 24)
        for k in range(-6, 7))
    # A shaft splitting into two condyles (branching), then the two ending at different heights.
    shaft = disk(3.5)
    two = sdf_bitmap(lambda i, j: (i - 4) ** 2 + (j - 7.5) ** 2 <= 9 or (i - 11) ** 2 + (j - 7.5) ** 2 <= 9)
    one_left = sdf_bitmap(lambda i, j: (i - 4) ** 2 + (j - 7.5) ** 2 <= 9)
    s["branching"] = (d + bitmap(shaft) + extrude(3) + bitmap(sdf_bitmap(
        lambda i, j: 2 <= i <= 13 and 5 <= j <= 10)) + bitmap(two) + extrude(2) + bitmap(one_left)
        + extrude(2))
    # A standing ring: one contour, two, one again.
    s["torus"] = d + voxelized(
        lambda i, j, k: 2 <= j <= 12 and (math.hypot(i - 7.5, k - 6) - 4.5) ** 2 <= 4, 13)
    cshape = sdf_bitmap(lambda i, j: 16 <= (i - 7.5) ** 2 + (j - 7.5) ** 2 <= 49
                        and not (i > 9 and abs(j - 7.5) < 3))
    s["c_shape"] = d + bitmap(cshape) + extrude(7)
    s["shifted_cylinder"] = d + bitmap(disk(5)) + extrude(4) + copy(8, 0) + copy(-8, 0) + extrude(4)
    s["hollow_tube"] = d + bitmap(sdf_bitmap(
        lambda i, j: 9 <= (i - 7.5) ** 2 + (j - 7.5) ** 2 <= 49)) + extrude(6)
    s["two_blobs"] = (d + bitmap(disk(3, 4, 4)) + bitmap(disk(3, 4, 4), 20, 0, step=0)
                      + extrude(5))
    s["diagonal_pixels"] = d + bitmap(["#.#.", ".#.#", "#.#.", ".#.#"]) + extrude(3)
    s["single_slice"] = d + bitmap(disk(5))
    s["two_slices"] = d + bitmap(disk(5)) + bitmap(disk(4))
    s["slice_gap"] = d + bitmap(disk(5)) + extrude(3) + copy(step=8) + extrude(3)
    s["descending_slices"] = d + bitmap(disk(5), step=8) + copy(step=-1) + copy(step=-1) + copy(step=-1)
    s["big_ellipses"] = d + b"".join(ellipse(0, 0, 200 - 10 * k, 150, 120) for k in range(8))
    s["deep_tree"] = header(leaf=1) + bitmap(disk(6)) + extrude(11)
    s["deep_tree_scanner_axes"] = header(leaf=2, flags=1) + voxelized(
        lambda i, j, k: (i - 7.5) ** 2 + (j - 7.5) ** 2 + (k - 6) ** 2 <= 42, 13)
    s["depth_one"] = header(depth=1) + bitmap(disk(6)) + extrude(6)
    s["no_caps_no_fallback"] = header(flags=2 | 4) + bitmap(disk(5)) + extrude(5)
    s["tiny_gap_threshold"] = header(leaf=3, gap=1, pair=1, finish=1) + bitmap(disk(6)) + extrude(8)
    s["no_reclassify"] = header(flags=8, run=1, leaf=3) + bitmap(cshape) + extrude(6)
    for name, direction in [("mirrored_k", 1), ("swapped_ij", 2), ("rotated", 3), ("oblique", 4),
                            ("gantry_tilt", 5)]:
        s["frame_" + name] = header(direction=direction) + bitmap(disk(5)) + extrude(6)
    s["anisotropic"] = header(in_plane=5, slice_sp=4) + bitmap(disk(6)) + extrude(6)
    s["far_origin"] = header(origin=3) + bitmap(disk(5)) + extrude(5)
    # Degenerate contours.
    s["duplicate_points"] = d + ellipse(0, 0, 3, 3, 60) + copy() + copy()
    s["collinear_runs"] = d + b"".join(polygon([(0, 0), (4, 0), (8, 0), (12, 0), (12, 4), (12, 8),
                                                 (6, 8), (0, 8), (0, 4)]) for _ in range(4))
    s["self_touching"] = d + b"".join(chain(0, 0, [(0, 8), (2, 8), (4, 8), (2, 8), (0, 8), (6, 8),
                                                   (4, 8)]) for _ in range(4))
    s["zero_area"] = d + polygon([(0, 0), (8, 0), (16, 0), (8, 0)]) + copy() + copy()
    s["repeated_point_chain"] = d + b"".join(chain(0, 0, [(0, 0), (0, 6), (2, 0), (2, 6), (4, 6),
                                                          (6, 6), (6, 0)]) for _ in range(3))
    s["clockwise"] = d + bitmap(disk(5)) + extrude(4) + ellipse(14, 14, 8, 8, 20, reverse=True)
    s["huge_coordinates"] = d + b"".join(huge(60, [(0, 0), (4, 0), (4, 4), (0, 4)]) for _ in range(3))
    s["nan_points"] = d + raw([(0, 0), (2, 0), (float("nan"), 1), (0, 2)]) + copy() + copy()
    s["inf_points"] = d + raw([(0, 0), (float("inf"), 0), (2, 2), (0, 2)]) + copy()
    s["absolute_far_slices"] = d + bitmap(disk(5)) + copy() + copy(at=30000) + copy()
    for name, spacing in [("zero_spacing", 12), ("negative_spacing", 13), ("nan_spacing", 14)]:
        s[name] = header(slice_sp=spacing) + bitmap(disk(4)) + extrude(3)
    s["singular_direction"] = header(direction=6) + bitmap(disk(4)) + extrude(3)
    return s


def workspace_seeds():
    options = {"segmentation.threshold_hu": 200, "segmentation.fill_holes": 1,
               "segmentation.min_fragment_mm3": 100,
               "contours.tolerance_mm": 0, "tree.max_depth": 7, "tree.max_leaf_points": 1500,
               "tree.principal_axes": 1, "clusters.distance_mm": 0,
               "patches.isolated_run_points": 2, "patches.two_to_two_mm": 8,
               "patches.finish_factor": 2, "sewing.max_gap_mm": 3, "sewing.fill_caps": 1,
               "sewing.fallback": 1}
    full = {"format": "fragmesh-workspace", "version": 1, "input": "phantom:pelvis",
            "labels": "", "options": options, "layers": {"mesh": True, "contours": False},
            "cone_level": 2,
            "camera": {"position": [0, -300, 0], "focal_point": [0, 0, 0], "view_up": [0, 0, 1],
                       "view_angle": 30}}
    s = {"full": json.dumps(full, indent=2),
         "minimal": json.dumps({"format": "fragmesh-workspace"}),
         "no_camera": json.dumps({k: v for k, v in full.items() if k != "camera"}),
         "one_option": json.dumps({"format": "fragmesh-workspace", "options": {"sewing.max_gap_mm": 1.5}}),
         "future_version": json.dumps({**full, "version": 99, "new_field": [1, 2]}),
         "unknown_option": json.dumps({"format": "fragmesh-workspace", "options": {"x.y": 1}}),
         "out_of_range": json.dumps({"format": "fragmesh-workspace", "options": {"tree.max_depth": 99}}),
         "not_integer": json.dumps({"format": "fragmesh-workspace", "options": {"tree.max_depth": 2.5}}),
         "string_value": json.dumps({"format": "fragmesh-workspace", "options": {"tree.max_depth": "7"}}),
         "wrong_format": json.dumps({"format": "something-else"}),
         "camera_short": json.dumps({"format": "fragmesh-workspace", "camera": {"position": [1, 2]}}),
         "layers_wrong_type": json.dumps({"format": "fragmesh-workspace", "layers": [1, 2]}),
         "unicode_paths": json.dumps({"format": "fragmesh-workspace", "input": "/data/Bécken ü/ct.nii",
                                      "labels": "\u0000x"}),
         "truncated": json.dumps(full)[:120],
         "not_json": "fragmesh workspace\n"}
    return {k: v.encode() for k, v in s.items()}


def main():
    for target, seeds in [("fuzz_contours", contour_seeds()), ("fuzz_workspace", workspace_seeds())]:
        folder = OUT / target
        folder.mkdir(parents=True, exist_ok=True)
        for old in folder.iterdir():
            old.unlink()
        for name, data in seeds.items():
            (folder / name).write_bytes(data)
        print(f"{folder}: {len(seeds)} files, {sum(len(v) for v in seeds.values())} bytes")


main()
