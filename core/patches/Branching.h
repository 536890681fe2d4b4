#pragma once
/// @file Branching.h
/// One-to-two sewing (paper 2.4.2), generalised to one-to-k: one polyline C on one slice and
/// k >= 2 sub-polylines on the adjacent slice that lie along it.
#include "core/geometry/PointCloud.h"
#include "core/patches/PatchOptions.h"
#include "core/patches/Polylines.h"
#include "core/patches/Triangle.h"

#include <span>
#include <vector>

namespace fm {

/// Sews the leaves one after the other along @p centre:
/// - the leaves are ordered by the position on C of the point nearest their first point (a closed
///   C is cut at the first leaf's position; a closed leaf is cut at its point farthest from C, so
///   its seam faces the crotch between branches rather than C);
/// - each leaf is zipped to C from the C point nearest its first point, strictly after the last
///   C point the previous leaf used (so consecutive leaves share no C point: the crotch between
///   them is one boundary notch, not a pinched vertex), except that once C is used up the
///   remaining leaves are fanned to C's last point (a pinch there, rather than unsewn leaves);
///   C points skipped in between are fanned back to the leaf's first point within the limit;
/// - when a leaf is used up, C's next points are fanned to its last point while within
///   options.finishFactor × the directed mean distance leaf -> C, or while the leaf's end is no
///   farther from them than the next leaf's first point (the paper's switch rule).
/// Triangles are outward in index space. Points no rule reaches stay unused (patch boundary).
/// @param centreIsLower  C lies on slice k and the leaves on k + 1 (else the reverse)
/// Preconditions: leaves non-empty, all on the slice adjacent to C's.
std::vector<Triangle> sewOneToMany(const PointCloud& cloud, const Polyline& centre,
                                   bool centreIsLower, std::span<const Polyline* const> leaves,
                                   const PatchOptions& options);

}  // namespace fm
