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

/// Ear clipping of the simple polygon @p loop (ids of points on one slice; the last connects to
/// the first), on the mm positions projected along the coordinate axis nearest the slice normal
/// (the coordinates the validators see). Triangles keep the loop's orientation: each is
/// (prev, ear, next) in loop order, so a loop counter-clockwise in (i, j) gives triangles facing
/// +k in index space and a clockwise one triangles facing -k. Either orientation is accepted.
/// An ear must be strictly convex and hold no other loop vertex inside or on its boundary.
/// An ear whose cut (the diagonal from its previous to its next vertex) @p diagonalExists
/// returns true for is not taken (a diagonal that already is an edge of the surface). A point
/// the loop visits twice (a keyhole's bridge walked both ways) is that corner, not inside an ear.
/// @p plane Grid clips the grid coordinates (i, j) instead: for a loop over two slices (a
/// terrain), the projection along the slice axis, in which slices do not shift against each
/// other whatever the frame's directions.
/// @return n - 2 triangles, or nullopt when no ear can be found (a non-simple or zero-area loop)
enum class EarClipPlane { NearestAxis, Grid };
std::optional<std::vector<Triangle>> earClip(
    const PointCloud& cloud, std::span<const PointId> loop,
    const std::function<bool(PointId, PointId)>& diagonalExists = nullptr,
    EarClipPlane plane = EarClipPlane::NearestAxis);

}  // namespace fm
