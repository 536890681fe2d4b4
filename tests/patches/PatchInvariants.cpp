#include "tests/patches/PatchInvariants.h"

#include "core/patches/TriangleSetCheck.h"

#include <Eigen/Geometry>  // cross
#include <Eigen/LU>        // determinant
#include <algorithm>
#include <set>

namespace fm::test {
namespace {

/// The triangle's in-slice edge is a contour edge, run along the contour when it lies on the
/// lower slice and against it on the upper one (reversed for a mirrored grid frame): the
/// orientation rule of Strip.h, which makes normals point out of the bone.
bool followsContours(const PointCloud& cloud, const Triangle& t, int lowerSlice) {
  const GridFrame& f = cloud.frame;
  const bool mirrored = (f.direction * f.spacing.asDiagonal()).determinant() < 0.0;
  for (int k = 0; k < 3; ++k) {
    const PointId p = t[k], q = t[(k + 1) % 3];
    if (cloud[p].slice != cloud[q].slice) continue;
    const bool lower = cloud[p].slice == lowerSlice;
    return (lower != mirrored) ? cloud[p].next == q : cloud[q].next == p;
  }
  return false;
}

}  // namespace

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
    if (!followsContours(cloud, t, lo)) {
      return ::testing::AssertionFailure() << "triangle (" << t[0] << ", " << t[1] << ", " << t[2]
                                           << ") is not a contour edge oriented outward";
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
