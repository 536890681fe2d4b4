#pragma once
/// @file PatchOptions.h
/// User-facing parameters of patch generation (paper section 2.4). Shown in the viewer's panel.

namespace fm {

struct PatchOptions {
  /// Finish rule (paper 2.4.1 and 2.4.2, the paper uses 2): once one polyline of a strip is used
  /// up, the remaining points of the other are fanned to its last point while their distance stays
  /// below finishFactor × the mean distance between the two polylines. Points beyond stay as patch
  /// boundary for the sewing stage. Dimensionless, > 0.
  double finishFactor = 2.0;

  /// Pairing threshold (paper 2.4.3): when a slice pair holds two or more polylines on either
  /// slice, a lower and an upper polyline are sewn together only if their mean distance is below
  /// this (mm; measured from the shorter-reaching polyline, so a sub-polyline pairs with the long
  /// polyline it lies along). Should exceed the slice spacing. A polyline without a partner is a
  /// branch end. A lone polyline facing a lone polyline is always sewn, as in the paper.
  double maxPairMeanDistanceMm = 8.0;

  /// Isolated runs (paper section 3): an open polyline of at most this many points on a slice that
  /// also holds a longer polyline of the cluster is not sewn: it is a few points of this cone
  /// stranded inside another cone's contour stretch, and sewing it would both change the case of
  /// the slice pair and leave holes. It is reported for reclassification (absorbIsolatedRuns).
  /// Points; 0 turns the rule off.
  int isolatedRunMaxPoints = 2;

  bool operator==(const PatchOptions&) const = default;
};

/// Throws InputError (with the offending value) when an option is out of range.
void validate(const PatchOptions& options);

}  // namespace fm
