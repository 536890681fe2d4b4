#pragma once
/// @file TriangleIntersection.h
/// Exact intersection test of two closed triangles of one mesh, aware of the vertices they share.
#include "core/mesh/TriangleSoup.h"

#include <span>

namespace fm {

/// True when triangles @p t and @p u (indices into @p positions, mm) intersect anywhere beyond the
/// vertices and edge they share by index: two triangles sharing an edge intersect only if they
/// are coplanar and fold onto each other; two sharing a vertex only if they meet at another
/// point too; disjoint triangles if their closed point sets touch at all.
/// Preconditions: neither triangle is degenerate (repeated index or collinear corners), and they
/// do not share all three indices (such pairs are duplicates, counted as such).
/// Exact: every decision is an exact orientation sign (core/mesh/Predicates.h).
bool trianglesIntersect(std::span<const Vec3> positions, const Triangle& t, const Triangle& u);

namespace detail {
/// trianglesIntersect() without its 2D shortcut for triangles touching across an axis plane:
/// the reference the tests compare the shortcut with.
bool trianglesIntersectIn3d(std::span<const Vec3> positions, const Triangle& t, const Triangle& u);
}  // namespace detail

}  // namespace fm
