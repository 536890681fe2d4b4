#pragma once
/// @file ContourInput.h
/// The fuzzers' contour-set format: arbitrary bytes decoded into one fragment piece's contours
/// and the engine's options. Every byte string decodes to something (missing bytes read as 0), so
/// the fuzzer never wastes runs on a parse error; the format is built so that both
/// marching-squares-like stacks (bitmap slices, extrusions) and degenerate input (duplicate
/// points, collinear runs, self-touching loops, zero area, huge and non-finite coordinates, bad
/// spacing) are a few bytes away.
///
/// Layout (all multi-byte values little-endian):
///   header, 5 bytes (indices into the tables of ContourInput.cpp; all zero = default options on
///   a 1 mm grid with identity directions):
///     [0] low 4 bits in-plane spacing, high 4 bits slice spacing (includes 0, -1, NaN, inf)
///     [1] bits 0-2 direction matrix, bits 3-5 origin
///     [2] bit 0 scanner axes (tree.principalAxes off), bit 1 no caps, bit 2 no fallback,
///         bit 3 no isolated-run reclassification, bits 5-7 tree.maxDepth
///     [3] bits 0-2 tree.maxLeafPoints, bits 3-5 sewing.maxGapMm, bits 6-7 isolatedRunMaxPoints
///     [4] bits 0-2 patch.maxPairMeanDistanceMm, bits 3-5 patch.finishFactor,
///         bits 6-7 cluster distance (unset = derived from the grid)
///   then records until the bytes run out, each an op byte and its operands:
///     op bits 0-2 kind, bit 3 reverse the loops' orientation, bits 5-7 slice step from the
///     previous record's slice {+1, 0, +2, -1, +3, -3, +8, int16 absolute slice follows}
///     (the first record's "previous slice" is -1).
///     Coordinates are grid indices in half-voxel units (v / 2), so the marching-squares positions
///     (one coordinate integral, the other at .5) and everything else are reachable.
///     kind 0 bitmap   w, h (1..16 each: byte % 16 + 1), x0, y0 (int8 voxels), ceil(w h / 8)
///                     bytes of pixels row by row, LSB first: the outer contours of the slice
///                     image by marching squares (as the imaging stage makes them)
///     kind 1 polygon  n (3..255: byte, at least 3), n x (int8 i, int8 j) half-voxels
///     kind 2 chain    x0, y0 (int8 half-voxels), n, n steps: bits 0-2 direction (E, NE, N, NW, W,
///                     SW, S, SE), bits 3-7 length in half-voxels (0 repeats the point)
///     kind 3 raw      n (byte % 32 + 3), n x (double i, double j): NaN, inf, denormals
///     kind 4 copy     dx, dy (int8 half-voxels): the previous record's loops, shifted
///     kind 5 ellipse  cx, cy (int8 half-voxels), rx, ry (uint8 half-voxels), n (byte + 3)
///                     points on the ellipse, rounded to half-voxels (duplicates when n is large)
///     kind 6 huge     e (scale 2^(e % 64)), n (3..255), n x (int8, int8) times the scale
///     kind 7 extrude  c (byte % 32 + 1), dx, dy (int8 half-voxels): the previous record's loops
///                     repeated on the next c slices, each step shifted by (dx, dy)
///   Decoding stops once kMaxPoints points or kMaxContours contours would be exceeded, which
///   keeps the slowest stages (fallback O(n^3), the exact self-intersection test) at fuzzing
///   speed.
#include "core/geometry/Contours.h"
#include "core/sewing/MeshFragment.h"

#include <cstddef>
#include <cstdint>
#include <span>

namespace fm::fuzz {

inline constexpr std::size_t kMaxPoints = 1200;
inline constexpr std::size_t kMaxContours = 200;

struct ContourCase {
  FragmentContours fragment;  ///< outer contours, sorted by slice (stable), as the pipeline hands
                              ///< them to the engine
  MeshingOptions options;
};

/// Decodes @p bytes (any content) into a contour set and options.
ContourCase decodeContourCase(std::span<const std::uint8_t> bytes);

}  // namespace fm::fuzz
