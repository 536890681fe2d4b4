#include "core/tetratree/EuclideanClusters.h"

#include "core/geometry/Error.h"

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace fm {

namespace {

/// nanoflann's view of the selected points: index i is ids[i].
struct SelectionAdaptor {
  const PointCloud& cloud;
  std::span<const PointId> ids;

  std::size_t kdtree_get_point_count() const { return ids.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const {
    return cloud.points[ids[i]].position[static_cast<Eigen::Index>(dim)];
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using KdTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, SelectionAdaptor>,
                                        SelectionAdaptor, 3, std::uint32_t>;

/// Collects the unvisited neighbours straight into the BFS queue, so a dense neighbourhood costs
/// no intermediate vector.
struct FrontierCollector {
  double radiusSquared;
  std::vector<char>& visited;
  std::vector<std::uint32_t>& queue;

  void init() {}
  std::size_t size() const { return 0; }
  bool full() const { return true; }
  double worstDist() const { return radiusSquared; }
  bool addPoint(double distSquared, std::uint32_t index) {
    if (distSquared < radiusSquared && !visited[index]) {
      visited[index] = 1;
      queue.push_back(index);
    }
    return true;
  }
};

}  // namespace

ClusterOptions clusterOptionsFor(const GridFrame& frame) {
  const double inPlaneDiagonal = std::hypot(frame.spacing.x(), frame.spacing.y());
  return ClusterOptions{1.5 * std::max(frame.spacing.z(), inPlaneDiagonal)};
}

std::vector<std::vector<PointId>> euclideanClusters(const PointCloud& cloud,
                                                    std::span<const PointId> ids,
                                                    double distanceMm) {
  if (!(distanceMm > 0)) {
    throw InputError("Cluster distance must be positive (got " + std::to_string(distanceMm) +
                     " mm).");
  }
  std::vector<std::vector<PointId>> clusters;
  if (ids.empty()) return clusters;
  // Seeds in increasing id order make the output order independent of the input order.
  std::vector<std::uint32_t> bySmallestId(ids.size());
  for (std::uint32_t i = 0; i < ids.size(); ++i) bySmallestId[i] = i;
  std::sort(bySmallestId.begin(), bySmallestId.end(),
            [&](std::uint32_t a, std::uint32_t b) { return ids[a] < ids[b]; });

  const SelectionAdaptor adaptor{cloud, ids};
  KdTree index(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  std::vector<char> visited(ids.size(), 0);
  std::vector<std::uint32_t> queue;
  const nanoflann::SearchParams params(32, 0.0f, false);
  for (const std::uint32_t seed : bySmallestId) {
    if (visited[seed]) continue;
    visited[seed] = 1;
    queue.assign(1, seed);
    FrontierCollector collector{distanceMm * distanceMm, visited, queue};
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const Vec3 p = cloud.points[ids[queue[head]]].position;
      index.findNeighbors(collector, p.data(), params);
    }
    std::vector<PointId> cluster(queue.size());
    for (std::size_t i = 0; i < queue.size(); ++i) cluster[i] = ids[queue[i]];
    std::sort(cluster.begin(), cluster.end());
    clusters.push_back(std::move(cluster));
  }
  return clusters;
}

}  // namespace fm
