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

/// The boundary of @p tris as loops when it may touch itself at a point (a pinch: a point where
/// two or more fans of @p tris meet, each with a boundary half-edge into it and one out).
struct PinchedLoops {
  /// Each loop in the order of its half-edges. At a pinch each fan's way in is followed by the
  /// same fan's way out, so the loops are those of the surface with each pinch cut apart into
  /// its fans: they may revisit the pinch or share it with another loop.
  std::vector<std::vector<PointId>> loops;
  /// Fans past the first at each pinch, summed: the points the cut would add.
  std::size_t extraFans = 0;
  std::vector<PointId> pinches;  ///< the points where fans meet, sorted
};
/// nullopt unless the boundary is such loops (every boundary half-edge on one, no open end) and
/// each half-edge is one triangle's (no degenerate triangle, no edge run twice one way).
std::optional<PinchedLoops> pinchedBoundaryLoops(std::span<const Triangle> tris);

/// The boundary of @p tris as loops, each in the order of its half-edges; nullopt unless every
/// boundary point begins exactly one boundary half-edge (the loops are simple and apart): the
/// pinched loops of a boundary with no pinch.
std::optional<std::vector<std::vector<PointId>>> boundaryLoops(std::span<const Triangle> tris);

/// Whether @p loop runs along exactly @p edges (boundaryHalfEdges of its fill): its consecutive
/// points, less the slits it walks both ways (a fill joins a slit's two sides, so neither is on
/// the boundary).
bool loopRuns(std::span<const PointId> loop, std::span<const std::pair<PointId, PointId>> edges);

}  // namespace fm
