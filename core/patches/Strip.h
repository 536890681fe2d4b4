#pragma once
/// @file Strip.h
/// The paper's greedy strip rule (2.4.1), the primitive every sewing case reduces to: two point
/// sequences on consecutive slices are zipped into a strip of triangles, each with two vertices on
/// one slice and one on the other.
#include "core/geometry/PointCloud.h"
#include "core/patches/Triangle.h"

#include <optional>
#include <span>
#include <vector>

namespace fm {

/// Where to start a strip and when its end fans stop.
struct StripPlan {
  /// The greedy zip starts at (lower[lowerStart], upper[upperStart]). Points before a start are
  /// fanned backwards to the other sequence's start point while within finishLimitMm (the finish
  /// rule run in reverse, so the start of the longer polyline is treated like its end). At most
  /// one of the two may be non-zero: two backward fans would share the start edge with the zip.
  std::size_t lowerStart = 0;
  std::size_t upperStart = 0;
  /// Finish rule: once one sequence is used up, the other's next points are fanned to its last
  /// point while their distance to it stays below this (mm).
  double finishLimitMm = 0.0;
  /// Fan every remaining point regardless of distance: a closed loop sewn to a closed loop, whose
  /// ring must close.
  bool fanAll = false;
  /// One-to-two switch rule (paper 2.4.2). When set, the named side is the shared polyline C and
  /// the other side a sub-polyline A followed by a next sub-polyline starting at nextBranchStart:
  /// the tail fan over C also continues while A's last point is no farther from C_j than
  /// nextBranchStart is, and stops otherwise.
  std::optional<PointId> nextBranchStart;
  bool centreIsLower = false;  ///< which side is C for nextBranchStart
};

/// Triangles of one strip and the index ranges of each sequence they use.
struct StripResult {
  std::vector<Triangle> triangles;
  std::size_t lowerBegin = 0, lowerEnd = 0;  ///< lower[lowerBegin, lowerEnd) used; empty if none
  std::size_t upperBegin = 0, upperEnd = 0;  ///< upper[upperBegin, upperEnd) used; empty if none
};

/// Sews @p lower (slice k) to @p upper (slice k + 1), both in contour (counter-clockwise) order.
/// Triangles are oriented outward in the (i, j, k) index frame: (A_i, A_{i+1}, B_j) and
/// (B_{j+1}, B_j, A_i). The greedy step advances on the shorter of |A_i B_{j+1}| and
/// |B_j A_{i+1}| (ties advance A).
/// Preconditions: both non-empty, starts inside their sequences, at most one start non-zero.
StripResult sewStrip(const PointCloud& cloud, std::span<const PointId> lower,
                     std::span<const PointId> upper, const StripPlan& plan);

}  // namespace fm
