#pragma once
/// @file EarClipping.h
/// Caps: a contour polygon triangulated in its own slice plane over its own vertices (no new
/// vertices), with exact orientation tests, so the collinear runs marching squares produces never
/// yield zero-area triangles.
#include "core/geometry/PointCloud.h"
#include "core/mesh/TriangleSoup.h"

#include <functional>
#include <optional>
#include <span>
#include <vector>

namespace fm {

/// Ear clipping of the simple polygon @p loop (ids of points; the last connects to the first) in
/// grid coordinates (i, j): the projection along the slice axis, exact for marching-squares
/// contours (half-integers). Points of one slice in a straight run are exactly collinear there
/// whatever the spacing; in mm a spacing such as 0.7 mm leaves them nearly collinear, and a
/// sliver ear cut across such a run flipped when binary STL rounded the coordinates to float
/// (the independent checker then counted crossings the double-precision validator did not).
/// A loop over two slices (a terrain) is clipped the same way; slices do not shift against
/// each other in grid coordinates, whatever the frame's directions. An ear must also be
/// strictly convex in the mm positions dropped onto the coordinate plane nearest the slice
/// plane (the numbers the validators test), which differ for points off the lattice.
/// Triangles keep the loop's orientation: each is (prev, ear, next) in loop order, so a loop
/// counter-clockwise in (i, j) gives triangles facing +k in index space and a clockwise one
/// triangles facing -k. Either orientation is accepted.
/// An ear must be strictly convex and hold no other loop vertex inside or on its boundary; a
/// point the loop visits twice (a keyhole's bridge walked both ways) is that corner, not inside
/// the ear. An ear whose cut (the diagonal from its previous to its next vertex)
/// @p diagonalExists returns true for is not taken (a diagonal that already is an edge of the
/// surface).
/// @return n - 2 triangles, or nullopt when no ear can be found (a non-simple or zero-area loop)
std::optional<std::vector<Triangle>> earClip(
    const PointCloud& cloud, std::span<const PointId> loop,
    const std::function<bool(PointId, PointId)>& diagonalExists = nullptr);

}  // namespace fm
