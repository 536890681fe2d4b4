#pragma once
/// @file EuclideanClusters.h
/// Euclidean cluster extraction (paper §2.4): the points of one cone that must be triangulated
/// together are those connected by chains of points closer than a threshold.
#include "core/geometry/PointCloud.h"

#include <span>
#include <vector>

namespace fm {

struct ClusterOptions {
  /// Two points closer than this (mm) are in the same cluster. A cluster must bridge consecutive
  /// slices of one surface, so the threshold has to exceed the slice spacing with room for
  /// oblique walls (the nearest point on the next contour is about spacing / sin(slope) away:
  /// x1.4 at 45 degrees). 4.5 mm = 1.5 x 3 mm covers the coarsest common CT slice spacing; for
  /// finer scans clusterOptionsFor() scales it down, which keeps thin walls (a 2 mm cortex seen
  /// from both sides in one cone) apart.
  double distanceMm = 4.5;
};

/// 1.5 x the largest voxel step of the grid (slice spacing, or the in-plane diagonal when
/// slices are thinner than pixels): the scan-specific version of the default above.
ClusterOptions clusterOptionsFor(const GridFrame& frame);

/// Clusters of the given points: connected components of the graph "distance < distanceMm".
/// Uses a kd-tree (nanoflann), O(n log n) for the densities of contour points.
/// @param[in] cloud       the points' positions (mm)
/// @param[in] ids         distinct ids into cloud, e.g. TetraTree::points(leaf)
/// @param[in] distanceMm  > 0
/// @return clusters with their ids sorted increasingly, clusters sorted by their smallest id;
///         every given id is in exactly one cluster.
std::vector<std::vector<PointId>> euclideanClusters(const PointCloud& cloud,
                                                    std::span<const PointId> ids,
                                                    double distanceMm);
inline std::vector<std::vector<PointId>> euclideanClusters(const PointCloud& cloud,
                                                           std::span<const PointId> ids,
                                                           const ClusterOptions& options) {
  return euclideanClusters(cloud, ids, options.distanceMm);
}

}  // namespace fm
