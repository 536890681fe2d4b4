#pragma once
/// @file SewingOptions.h
/// User-facing parameters of the sewing stage (paper 2.5): how patches are joined into one closed
/// mesh per fragment piece.
#include <cstddef>

namespace fm {

struct SewingOptions {
  /// Sewing threshold (paper 2.5): below the root, a gap between two patches is sewn at the
  /// lowest tetra-tree node holding both only when its width (the larger distance between the two
  /// patches' facing points on either slice) is at most this; wider gaps move up to the parent,
  /// and the root sews whatever is left. mm, > 0.
  double maxGapMm = 3.0;
  /// Close the first and last slice of the fragment and every contour that ends the stack
  /// (a branch end: no partner on the adjacent slice).
  bool fillCaps = true;
  /// Close every boundary loop the hierarchy leaves open by triangulating it over its own
  /// vertices (counted in SewingCounts::fallbackLoops).
  bool fallback = true;
  /// The fallback's minimum-area triangulation is O(n^3) time and O(n^2) memory: loops with more
  /// vertices than this are left open and reported. Vertices, >= 3.
  std::size_t maxFallbackLoopVertices = 600;
  /// Gap strips are tiled optimally (dynamic programming over the two chains, O(n m)) when
  /// n * m is at most this; longer strips use the paper's greedy one-to-one rule. Cells, >= 1.
  std::size_t maxOptimalStripCells = 4'000'000;

  /// Rounds of the final repair: triangles that cross another or meet at a pinched vertex are
  /// taken out with their slice-pair neighbours (one ring more each round) and their holes
  /// re-tiled crossing-aware. 0 turns the repair off. Rounds, >= 0.
  int repairRounds = 6;

  /// The work one sewing of a piece (sewFragment) may do, in exact crossing tests (triangle
  /// against triangle) per contour point, over all its strategies, repair rounds and re-fills
  /// (a slot retry is a new mesh of the piece, with a sewing of its own). Each fill
  /// has its own budget too; this one bounds their sum, which on a piece of noisy contours (a
  /// vertebra whose marrow is filled on some slices only) ran to minutes. Past it no fill
  /// searches further: the loops left open are closed by the fallback, no further repair round
  /// or strategy starts, and SewingCounts::workLimitReached says so. The pelves' pieces make
  /// under 100 tests per point, abdomen-ct's costliest about 12 400 over its four
  /// strategies, the long-bone phantom's shaft 3 200 (December 2026).
  /// A piece is given at least 1000 points' worth. 0 = no limit. Tests per point, >= 0.
  double workPerPoint = 20'000;

  bool operator==(const SewingOptions&) const = default;
};

/// Throws InputError (with the offending value) when an option is out of range.
void validate(const SewingOptions& options);

}  // namespace fm
