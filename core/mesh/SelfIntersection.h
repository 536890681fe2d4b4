#pragma once
/// @file SelfIntersection.h
/// All pairs of triangles of one surface that intersect beyond what they share.
#include "core/mesh/TriangleSoup.h"

#include <span>
#include <utility>
#include <vector>

namespace fm {

/// Pairs (i, j), i < j, of triangle indices of @p triangles (over @p positions, mm) that intersect
/// in the sense of trianglesIntersect(), sorted. Degenerate triangles (see isDegenerate()) and
/// pairs with the same three indices are skipped: they are counted by their own validators.
/// The broad phase is a bounding-box hierarchy traversed against itself, so the exact test runs
/// only on pairs whose boxes overlap (each pair once).
/// With @p firstNew > 0 only pairs with j >= firstNew are found: after triangles were appended
/// to a surface known to be free of crossings, the ones that involve the new triangles.
/// Precondition: every index is < positions.size().
std::vector<std::pair<std::size_t, std::size_t>> selfIntersectingPairs(
    std::span<const Vec3> positions, std::span<const Triangle> triangles, std::size_t firstNew = 0);

/// True when @p t repeats an index or its corners are exactly collinear (zero area).
bool isDegenerate(std::span<const Vec3> positions, const Triangle& t);

}  // namespace fm
