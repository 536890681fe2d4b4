#pragma once
/// @file SlabHoles.h
/// The holes the patches leave between two consecutive slices. Between slices k and k + 1 the
/// surface is a set of strips; whatever the patches did not cover there is bounded by contour
/// chains (the seams: contour edges whose ends lie in different patches, plus points no patch
/// used) and by the patches' end rungs. Tracing those boundaries needs no projection, so it is
/// not fooled by concave cross-sections (paper section 3, femoral condyles).
#include "core/geometry/PointCloud.h"
#include "core/mesh/TriangleSoup.h"

#include <cstdint>
#include <span>
#include <vector>

namespace fm {

/// One hole of one slice pair, as the loop of half-edges its filling triangles must use.
struct SlabHole {
  /// loop[i] -> loop[i + 1] (wrapping). Chains on slice k run forward in contour order, chains
  /// on slice k + 1 backward; a rung joins them. A loop on one slice only is a whole contour no
  /// patch touched on this side.
  std::vector<PointId> loop;
  bool closed = false;       ///< the trace returned to its start (false: broken input)
  std::vector<int> patches;  ///< owners of the patch rungs on the loop, sorted, unique
};

/// Traces every hole of slice pair (k, k + 1).
/// @param[in] cloud          the fragment's points
/// @param[in] lowerSlice     k
/// @param[in] lowerContours  contours on slice k (may be empty: below the first slice)
/// @param[in] upperContours  contours on slice k + 1 (may be empty: above the last slice)
/// @param[in] triangles      patch triangles spanning k, k + 1, outward in the (i, j, k) index
///                           frame (two vertices on one slice, one on the other)
/// @param[in] owner          patch index of each triangle
/// Where a vertex lies on several holes (its patch fans leave more than one gap around it) the
/// holes are separated by the order of the fans around the vertex.
std::vector<SlabHole> findSlabHoles(const PointCloud& cloud, int lowerSlice,
                                    std::span<const std::uint32_t> lowerContours,
                                    std::span<const std::uint32_t> upperContours,
                                    std::span<const Triangle> triangles,
                                    std::span<const int> owner);

}  // namespace fm
