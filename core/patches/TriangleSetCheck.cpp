#include "core/patches/TriangleSetCheck.h"

#include "core/mesh/EdgeTable.h"
#include "core/mesh/TriangleSoup.h"
#include "core/mesh/Validate.h"

#include <Eigen/Geometry>  // cross
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace fm {

void MinAngleHistogram::add(double minAngleDegrees) {
  const auto bin = static_cast<std::size_t>(std::clamp(minAngleDegrees / 10.0, 0.0, 5.0));
  ++bins[bin];
  minDeg = std::min(minDeg, minAngleDegrees);
}

void MinAngleHistogram::merge(const MinAngleHistogram& other) {
  for (std::size_t b = 0; b < bins.size(); ++b) bins[b] += other.bins[b];
  minDeg = std::min(minDeg, other.minDeg);
}

double minAngleDeg(const PointCloud& cloud, const Triangle& t) {
  // The smallest angle has the largest cotangent, u.v / |u x v|: one arctangent, at that corner.
  double cotangent = -HUGE_VAL, sine = 0.0, cosine = 0.0;
  for (int k = 0; k < 3; ++k) {
    const Vec3 u = cloud[t[(k + 1) % 3]].position - cloud[t[k]].position;
    const Vec3 v = cloud[t[(k + 2) % 3]].position - cloud[t[k]].position;
    const double area2 = u.cross(v).norm(), dot = u.dot(v);
    if (area2 <= 0.0) return 0.0;
    if (dot / area2 > cotangent) {
      cotangent = dot / area2;
      sine = area2;
      cosine = dot;
    }
  }
  return std::atan2(sine, cosine) * 180.0 / std::numbers::pi;
}

TriangleSetReport checkTriangles(const PointCloud& cloud, std::span<const Triangle> triangles,
                                 std::span<const PointId> points) {
  // The checks run on the triangles over dense local ids (their corners, sorted, are also the
  // points used), where the edge table and the fan check take their linear paths: this runs
  // once per patch, so it must stay linear in the patch (up to the sorts).
  TriangleSetReport report;
  report.triangles = triangles.size();
  for (const Triangle& t : triangles) {
    const double angle = minAngleDeg(cloud, t);
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || angle <= 0.0)
      ++report.degenerateTriangles;
    else
      report.minAngles.add(angle);
  }
  const DenseTriangles dense = withDenseIds(triangles);
  const std::vector<PointId>& used = dense.ids;
  const std::vector<Triangle>& local = dense.triangles;

  const EdgeTable table = buildEdgeTable(local);
  report.duplicateTriangles = countDuplicateTriangles(local, table);
  for (std::size_t g = 0; g < table.edgeCount(); ++g) {
    const std::span<const EdgeUse> uses = table.edge(g);
    if (uses.size() > 2) ++report.nonManifoldEdges;
    if (uses.size() == 1) ++report.boundaryEdges;
    const auto forward =
        std::count_if(uses.begin(), uses.end(), [](const EdgeUse& u) { return u.forward; });
    // A directed edge used twice: two neighbours disagree on which side is outside.
    report.misorientedEdges += (forward > 1) + (std::ssize(uses) - forward > 1);
  }
  report.nonManifoldVertices = countNonManifoldVertices(local);

  std::vector<PointId> wanted(points.begin(), points.end());
  std::sort(wanted.begin(), wanted.end());
  wanted.erase(std::unique(wanted.begin(), wanted.end()), wanted.end());
  for (PointId p : wanted)
    report.uncoveredPoints += !std::binary_search(used.begin(), used.end(), p);
  return report;
}

}  // namespace fm
