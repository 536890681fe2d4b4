#pragma once
/// @file BoundaryLoop.h
/// The boundary of a patch of triangles, as the loop a re-fill of the same region must run
/// along (SewFragment's polish of stray fans re-fills a step's hole).
#include "core/mesh/TriangleSoup.h"

#include <optional>
#include <span>
#include <utility>
#include <vector>

namespace fm {

/// The boundary half-edges of @p tris (edges of one triangle), each as its triangle runs it,
/// sorted.
std::vector<std::pair<PointId, PointId>> boundaryHalfEdges(std::span<const Triangle> tris);

/// The boundary of @p tris as one loop, in the order of its half-edges (the order a re-fill of
/// the region must keep); nullopt unless the boundary is one simple loop (the triangles form a
/// disk).
std::optional<std::vector<PointId>> boundaryLoop(std::span<const Triangle> tris);

/// The boundary of @p tris as loops, each in the order of its half-edges; nullopt unless every
/// boundary point begins exactly one boundary half-edge (the loops are simple and apart).
std::optional<std::vector<std::vector<PointId>>> boundaryLoops(std::span<const Triangle> tris);

/// Whether @p loop runs along exactly @p edges (boundaryHalfEdges of its fill): its consecutive
/// points, less the slits it walks both ways (a fill joins a slit's two sides, so neither is on
/// the boundary).
bool loopRuns(std::span<const PointId> loop, std::span<const std::pair<PointId, PointId>> edges);

}  // namespace fm
