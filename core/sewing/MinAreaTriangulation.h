#pragma once
/// @file MinAreaTriangulation.h
/// The fallback for a non-planar boundary loop: the triangulation of the polygon over its own
/// vertices with least total area (dynamic programming over sub-polygons, O(n^3) time, O(n^2)
/// memory), avoiding diagonals that already are mesh edges.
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
///                    of its area (infinity: the triangle is not used); null: the area
/// @return nullopt when n < 3 or no triangulation avoids the forbidden diagonals (and, with
///         @p weight, the forbidden triangles)
std::optional<std::vector<Triangle>> minAreaTriangulation(
    const PointCloud& cloud, std::span<const PointId> loop,
    const std::function<bool(PointId, PointId)>& edgeExists,
    const std::function<double(std::size_t, std::size_t, std::size_t)>& weight = nullptr);

}  // namespace fm
