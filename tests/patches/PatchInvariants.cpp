#include "tests/patches/PatchInvariants.h"

#include "core/patches/TriangleSetCheck.h"

#include <Eigen/Geometry>  // cross
#include <algorithm>
#include <set>

namespace fm::test {

::testing::AssertionResult isSoundPatch(const PointCloud& cloud, const Patch& patch,
                                        std::span<const PointId> cluster) {
  const TriangleSetReport r = checkTriangles(cloud, patch.triangles, cluster);
  if (r.nonManifoldEdges || r.misorientedEdges || r.duplicateTriangles || r.degenerateTriangles) {
    return ::testing::AssertionFailure()
           << "non-manifold " << r.nonManifoldEdges << ", misoriented " << r.misorientedEdges
           << ", duplicate " << r.duplicateTriangles << ", degenerate " << r.degenerateTriangles;
  }
  const std::set<PointId> members(cluster.begin(), cluster.end());
  std::set<PointId> used;
  for (const Triangle& t : patch.triangles) {
    int lo = cloud[t[0]].slice, hi = lo;
    for (PointId p : t) {
      if (!members.contains(p)) return ::testing::AssertionFailure() << "foreign point " << p;
      lo = std::min(lo, cloud[p].slice);
      hi = std::max(hi, cloud[p].slice);
      used.insert(p);
    }
    if (hi != lo + 1) {
      return ::testing::AssertionFailure() << "triangle spans slices " << lo << ".." << hi;
    }
  }
  std::set<PointId> unsewn;
  for (const UnsewnPoint& u : patch.unsewn) {
    if (!members.contains(u.id) || used.contains(u.id) || !unsewn.insert(u.id).second) {
      return ::testing::AssertionFailure()
             << "unsewn point " << u.id << " is foreign, used or repeated";
    }
  }
  if (used.size() + unsewn.size() != members.size()) {
    return ::testing::AssertionFailure() << used.size() << " used + " << unsewn.size()
                                         << " unsewn != " << members.size() << " cluster points";
  }
  return ::testing::AssertionSuccess();
}

double outwardFraction(const PointCloud& cloud, const Patch& patch, Vec2 axis) {
  if (patch.triangles.empty()) return 0.0;
  std::size_t outward = 0;
  for (const Triangle& t : patch.triangles) {
    const Vec3 a = cloud[t[0]].position, b = cloud[t[1]].position, c = cloud[t[2]].position;
    const Vec3 normal = (b - a).cross(c - a);
    const Vec3 centroid = (a + b + c) / 3.0;
    const Vec3 radial(centroid.x() - axis.x(), centroid.y() - axis.y(), 0.0);
    if (normal.dot(radial) > 0.0) ++outward;
  }
  return static_cast<double>(outward) / static_cast<double>(patch.triangles.size());
}

}  // namespace fm::test
