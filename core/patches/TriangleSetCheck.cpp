#include "core/patches/TriangleSetCheck.h"

#include <Eigen/Geometry>  // cross
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <unordered_set>
#include <utility>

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
  double smallest = 180.0;
  for (int k = 0; k < 3; ++k) {
    const Vec3 u = cloud[t[(k + 1) % 3]].position - cloud[t[k]].position;
    const Vec3 v = cloud[t[(k + 2) % 3]].position - cloud[t[k]].position;
    const double area2 = u.cross(v).norm();
    if (area2 <= 0.0) return 0.0;
    smallest = std::min(smallest, std::atan2(area2, u.dot(v)) * 180.0 / std::numbers::pi);
  }
  return smallest;
}

TriangleSetReport checkTriangles(const PointCloud& cloud, std::span<const Triangle> triangles,
                                 std::span<const PointId> points) {
  TriangleSetReport report;
  report.triangles = triangles.size();
  std::map<std::pair<PointId, PointId>, std::size_t> undirected, directed;
  std::set<Triangle> seen;
  std::unordered_set<PointId> used;
  for (const Triangle& t : triangles) {
    Triangle key = t;
    std::sort(key.begin(), key.end());
    if (!seen.insert(key).second) ++report.duplicateTriangles;
    const double angle = minAngleDeg(cloud, t);
    if (key[0] == key[1] || key[1] == key[2] || angle <= 0.0) {
      ++report.degenerateTriangles;
    } else {
      report.minAngles.add(angle);
    }
    for (int k = 0; k < 3; ++k) {
      const PointId a = t[k], b = t[(k + 1) % 3];
      ++directed[{a, b}];
      ++undirected[{std::min(a, b), std::max(a, b)}];
      used.insert(a);
    }
  }
  for (const auto& [edge, count] : undirected) {
    if (count > 2) ++report.nonManifoldEdges;
    if (count == 1) ++report.boundaryEdges;
  }
  for (const auto& [edge, count] : directed) {
    if (count > 1) ++report.misorientedEdges;
  }
  std::unordered_set<PointId> uncovered;
  for (PointId p : points) {
    if (!used.contains(p)) uncovered.insert(p);
  }
  report.uncoveredPoints = uncovered.size();
  return report;
}

}  // namespace fm
