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
namespace {

/// Number of edge-connected fans among the triangles around each vertex, counted > 1.
std::size_t countBowties(std::span<const Triangle> triangles) {
  std::map<PointId, std::vector<std::pair<PointId, PointId>>> around;  // vertex -> opposite edges
  for (const Triangle& t : triangles) {
    for (int k = 0; k < 3; ++k) around[t[k]].push_back({t[(k + 1) % 3], t[(k + 2) % 3]});
  }
  std::size_t bowties = 0;
  for (const auto& [vertex, edges] : around) {
    // Fans = components of the graph on the link vertices whose edges are the opposite edges.
    std::map<PointId, PointId> parent;
    auto find = [&](PointId x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    for (const auto& [a, b] : edges) {
      parent.try_emplace(a, a);
      parent.try_emplace(b, b);
      parent[find(a)] = find(b);
    }
    std::set<PointId> roots;
    for (const auto& entry : parent) roots.insert(find(entry.first));
    if (roots.size() > 1) ++bowties;
  }
  return bowties;
}

}  // namespace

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
  report.nonManifoldVertices = countBowties(triangles);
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
