#pragma once
/// @file IsolatedRuns.h
/// The paper's first open case (section 3): a few points classified into one cone inside a
/// contour stretch that belongs to another. They split the other cone's polyline in two (a hole
/// in its patch) and stand alone in their own cone (wrong triangles). This is the paper's
/// "reclassifying the points" remedy, done on clusters so that it needs no tetra-tree: each such
/// run is moved into the cluster its contour neighbours belong to, before patches are built.
#include "core/geometry/PointCloud.h"

#include <cstddef>
#include <vector>

namespace fm {

struct AbsorbResult {
  std::size_t runs = 0;    ///< runs moved to another cluster
  std::size_t points = 0;  ///< points moved
};

/// Moves every maximal run of at most @p maxRunPoints consecutive contour points of one cluster
/// whose contour neighbours on both sides belong to other clusters:
/// - both neighbours in the same cluster: the run joins it (the split polyline heals);
/// - neighbours in two different clusters: the run joins the one whose adjacent run is longer,
///   and only if that run is longer than the run itself (ties: the neighbour before it).
/// Runs are judged on the input assignment, so the result does not depend on cluster order.
/// Points in no cluster are left alone and never absorb anything. Cluster order is kept; when
/// anything moved, every cluster ends sorted by id without duplicates; a cluster may become empty.
/// @param[in]     cloud         the fragment's points
/// @param[in,out] clusters      disjoint sets of point ids (e.g. every Euclidean cluster of every
///                              leaf cone)
/// @param[in]     maxRunPoints  points; <= 0 does nothing (use PatchOptions::isolatedRunMaxPoints)
/// @throws InputError if an id is out of range or in two clusters
AbsorbResult absorbIsolatedRuns(const PointCloud& cloud,
                                std::vector<std::vector<PointId>>& clusters, int maxRunPoints);

}  // namespace fm
