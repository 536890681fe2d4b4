#pragma once
/// @file PatchStats.h
/// What patch generation did, per cluster or summed over a fragment, for the reports and the
/// viewer. Every count is exact (no sampling).
#include "core/patches/TriangleSetCheck.h"

#include <cstddef>
#include <string>

namespace fm {

struct PatchStats {
  // Slice pairs (k, k + 1) with polylines on both slices, by how many polylines each side holds
  // once isolated runs are set aside (paper 2.4: the three cases it sews, and the rest).
  std::size_t slicePairs = 0;
  std::size_t oneToOne = 0;  ///< 1 and 1
  std::size_t oneToTwo = 0;  ///< 1 and 2, either way
  std::size_t twoToTwo = 0;  ///< 2 and 2
  std::size_t nToM = 0;      ///< any other count (paper section 3: more than two polylines)

  // Sewing groups (stars, Pairing.h) actually sewn.
  std::size_t oneToOneStrips = 0;    ///< one polyline to one polyline
  std::size_t oneToManyStars = 0;    ///< one polyline to two or more sub-polylines
  std::size_t closedLoopStrips = 0;  ///< groups with a closed polyline (a contour wholly in the
                                     ///< cluster, paper section 3)

  // Polylines and points left for the sewing stage or the caller.
  std::size_t branchEnds = 0;          ///< polyline sides facing an adjacent slice with no partner
  std::size_t isolatedRuns = 0;        ///< tiny runs left unsewn for reclassification
  std::size_t isolatedPoints = 0;      ///< points in them
  std::size_t absorbedRuns = 0;        ///< runs absorbIsolatedRuns moved (filled by the caller)
  std::size_t absorbedPoints = 0;      ///< points it moved (filled by the caller)
  std::size_t singleSlicePoints = 0;   ///< points on a slice with no cluster slice next to it
  std::size_t beyondFinishPoints = 0;  ///< points in sewn groups that the finish rule left out
  std::size_t branchEndPoints = 0;     ///< points of polylines sewn to neither adjacent slice

  // The triangle set.
  std::size_t points = 0;  ///< distinct points of the cluster
  std::size_t triangles = 0;
  std::size_t uncoveredPoints = 0;      ///< points in no triangle (= patch.unsewn.size())
  std::size_t nonManifoldEdges = 0;     ///< edges in more than two triangles (must be 0)
  std::size_t misorientedEdges = 0;     ///< directed edges used twice (must be 0)
  std::size_t boundaryEdges = 0;        ///< edges in one triangle: what the sewing stage closes
  std::size_t nonManifoldVertices = 0;  ///< vertices with two separate fans (TriangleSetCheck.h)
  std::size_t degenerateDropped = 0;    ///< degenerate or duplicate triangles removed (expect 0)
  std::size_t overusedDropped = 0;  ///< triangles that would reuse a directed edge or give an edge
                                    ///< a third triangle (two strips of one cone over one rung),
                                    ///< left out so the patch stays a manifold: a boundary the
                                    ///< sewing stage closes
  MinAngleHistogram minAngles;

  /// Adds @p other's counts (summing clusters into a fragment report).
  void add(const PatchStats& other);

  /// A few human-readable lines (counts and the min-angle histogram) for logs and reports.
  std::string summary() const;
};

}  // namespace fm
