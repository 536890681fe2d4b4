#pragma once
/// @file ChainStrip.h
/// The one-to-one rule between two chains of a gap (paper 2.4.1, applied to the gaps the patches
/// leave): a chain on slice k and a chain on slice k + 1 are tiled into one strip whose every
/// triangle has two vertices on one chain and one on the other. The tiling is optimal (minimum
/// total area, Fuchs-Kedem-Uselton) when small enough, which keeps neighbouring strips of one
/// slice pair from crossing where the paper's greedy rule can fold over at a concavity.
#include "core/geometry/PointCloud.h"
#include "core/mesh/TriangleSoup.h"

#include <functional>
#include <optional>
#include <span>
#include <vector>

namespace fm {

/// Tiles the strip from rung (lower[0], upper[0]) to rung (lower.back(), upper.back()).
/// Triangles are (L_i, L_{i+1}, U_j) and (U_{j+1}, U_j, L_i): outward in the (i, j, k) index
/// frame when both chains run in contour (counter-clockwise) order, lower being slice k.
/// Every chain edge is used once, the two end rungs once each; where a chain passes a point
/// twice (a keyhole), no rung is used twice in one direction.
/// @param[in] cloud        positions (mm) of the ids
/// @param[in] lower,upper  non-empty; not both of length 1
/// @param[in] edgeExists   an interior rung (L_i, U_j) that this returns true for is avoided (it
///                         would give an existing edge a third use); null: nothing is avoided
/// @param[in] maxOptimalCells  above lower.size() * upper.size() cells the greedy rule is used
/// @param[in] extraCost    added to a triangle's area in the optimal tiling, >= 0; +infinity:
///                         the triangle is never used. Asked first only of the least-area
///                         tiling's triangles (that tiling is returned when they all cost 0). The
///                         slab's crossing test goes here, so that a fill goes round its neighbours
///                         instead of through them (or, where it cannot, crosses as few as it can).
///                         Null: area only. Ignored by the greedy rule.
/// @return the triangles, or nullopt when every tiling needs an avoided rung or a triangle of
///         infinite cost
std::optional<std::vector<Triangle>> tileChains(
    const PointCloud& cloud, std::span<const PointId> lower, std::span<const PointId> upper,
    const std::function<bool(PointId, PointId)>& edgeExists, std::size_t maxOptimalCells,
    const std::function<double(const Triangle&)>& extraCost = nullptr);

}  // namespace fm
