#include "core/patches/Polylines.h"

#include "core/geometry/Error.h"

#include <algorithm>
#include <cassert>
#include <map>
#include <string>

namespace fm {
namespace {

class ClusterMembership {
 public:
  ClusterMembership(const PointCloud& cloud, std::span<const PointId> cluster)
      : ids_(cluster.begin(), cluster.end()) {
    std::sort(ids_.begin(), ids_.end());
    ids_.erase(std::unique(ids_.begin(), ids_.end()), ids_.end());
    if (!ids_.empty() && ids_.back() >= cloud.size()) {
      throw InputError("Cluster holds point id " + std::to_string(ids_.back()) +
                       " but the point cloud has only " + std::to_string(cloud.size()) +
                       " points: the cluster was built from another cloud.");
    }
    visited_.assign(ids_.size(), false);
  }

  const std::vector<PointId>& ids() const { return ids_; }
  bool contains(PointId id) const { return std::binary_search(ids_.begin(), ids_.end(), id); }
  bool visited(PointId id) const { return visited_[slot(id)]; }
  void visit(PointId id) { visited_[slot(id)] = true; }

 private:
  std::size_t slot(PointId id) const {
    return static_cast<std::size_t>(std::lower_bound(ids_.begin(), ids_.end(), id) - ids_.begin());
  }
  std::vector<PointId> ids_;
  std::vector<bool> visited_;
};

/// The run through @p seed: walks back to where the contour enters the cluster, then forward.
Polyline traceRun(const PointCloud& cloud, const ClusterMembership& members, PointId seed) {
  Polyline line;
  line.slice = cloud[seed].slice;
  line.contour = cloud[seed].contour;
  PointId start = seed;
  while (members.contains(cloud[start].prev) && cloud[start].prev != seed)
    start = cloud[start].prev;
  line.closed = members.contains(cloud[start].prev) && cloud[start].prev == seed;
  if (line.closed) start = cloud.contourStart[line.contour];  // smallest id: deterministic cut
  PointId p = start;
  do {
    line.points.push_back(p);
    p = cloud[p].next;
  } while (p != start && members.contains(p));
  return line;
}

}  // namespace

std::vector<SlicePolylines> extractPolylines(const PointCloud& cloud,
                                             std::span<const PointId> cluster) {
  ClusterMembership members(cloud, cluster);
  std::map<int, std::vector<Polyline>> bySlice;
  for (PointId seed : members.ids()) {
    if (members.visited(seed)) continue;
    Polyline line = traceRun(cloud, members, seed);
    for (PointId p : line.points) members.visit(p);
    bySlice[line.slice].push_back(std::move(line));
  }
  std::vector<SlicePolylines> result;
  result.reserve(bySlice.size());
  for (auto& [slice, lines] : bySlice) {
    std::sort(lines.begin(), lines.end(), [](const Polyline& x, const Polyline& y) {
      return x.contour != y.contour ? x.contour < y.contour : x.points.front() < y.points.front();
    });
    result.push_back(SlicePolylines{slice, std::move(lines)});
  }
  return result;
}

std::vector<PointId> sewingSequence(const Polyline& polyline, std::size_t start) {
  if (!polyline.closed) {
    assert(start == 0);
    return polyline.points;
  }
  const std::size_t n = polyline.points.size();
  assert(start < n);
  std::vector<PointId> sequence;
  sequence.reserve(n + 1);
  for (std::size_t k = 0; k <= n; ++k) sequence.push_back(polyline.points[(start + k) % n]);
  return sequence;
}

}  // namespace fm
