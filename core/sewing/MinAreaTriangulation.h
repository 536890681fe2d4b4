#pragma once
/// @file MinAreaTriangulation.h
/// The triangulation of a boundary loop over its own vertices with least total area, or least
/// total weight (dynamic programming over sub-polygons, O(n^3) time, O(n^2) memory), avoiding
/// diagonals that already are mesh edges: the fallback for a non-planar loop, and a stray fan's
/// terrain (the sewing's polish, with weights).
#include "core/geometry/PointCloud.h"
#include "core/mesh/TriangleSoup.h"

#include <functional>
#include <optional>
#include <span>
#include <vector>

namespace fm {

/// Triangulates @p loop (ids; the last connects to the first) into n - 2 triangles (v_i, v_k,
/// v_j), i < k < j in loop order, so each loop edge keeps its direction. Zero-area triangles
/// (exactly collinear corners) are not used.
/// @param[in] edgeExists  a diagonal it returns true for is not used; null: none avoided
/// @param[in] weight  the cost of triangle (loop[i], loop[k], loop[j]), i < k < j, used instead
///                    of its area (infinity: the triangle is not used); null: the area. It is
///                    not asked about zero-area triangles, which are never used
/// @return nullopt when n < 3 or no triangulation avoids the forbidden diagonals (and, with
///         @p weight, the forbidden triangles)
std::optional<std::vector<Triangle>> minAreaTriangulation(
    const PointCloud& cloud, std::span<const PointId> loop,
    const std::function<bool(PointId, PointId)>& edgeExists,
    const std::function<double(std::size_t, std::size_t, std::size_t)>& weight = nullptr);

}  // namespace fm
