#pragma once
/// @file OneToOne.h
/// One-to-one sewing (paper 2.4.1) of a polyline on slice k to a polyline on slice k + 1, with
/// the start alignment the paper leaves open and closed loops (paper section 3, a small contour
/// lying wholly in one cone).
#include "core/geometry/PointCloud.h"
#include "core/patches/PatchOptions.h"
#include "core/patches/Polylines.h"
#include "core/patches/Triangle.h"

#include <vector>

namespace fm {

/// Sews @p lower (slice k) to @p upper (slice k + 1) into one strip, triangles outward in index
/// space (see Strip.h).
/// - open to open: both start at their first points, except that when one polyline starts well
///   before the other (the other's first point is nearer a later point in the first half of it),
///   the zip starts there and the overhang is fanned back within the finish limit;
/// - closed to open (either way): the loop is cut at its point nearest the open polyline's first
///   point and sewn round to that point again, so the loop can be used whole (the part of it
///   facing no part of the open polyline stays boundary, one contiguous run);
/// - closed to closed: both loops are cut at their closest pair of points and every point is
///   sewn (a closed ring, no finish limit).
/// Points the finish rule cannot reach stay unused (patch boundary). The finish limit is
/// options.finishFactor × meanDistanceMm(lower, upper).
/// Preconditions: lower.slice + 1 == upper.slice, both non-empty.
std::vector<Triangle> sewOneToOne(const PointCloud& cloud, const Polyline& lower,
                                  const Polyline& upper, const PatchOptions& options);

}  // namespace fm
