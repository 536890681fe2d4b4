#pragma once
/// @file TriangleSetCheck.h
/// Topology and coverage checks of a triangle set over contour points, for tests and reports.
#include "core/geometry/PointCloud.h"
#include "core/patches/Triangle.h"

#include <array>
#include <cstddef>
#include <span>

namespace fm {

/// Distribution of the smallest angle of each triangle, in 10-degree bins [0,10) ... [50,60].
struct MinAngleHistogram {
  std::array<std::size_t, 6> bins{};
  double minDeg = 60.0;  ///< smallest angle seen (degrees); 60 when empty

  void add(double minAngleDeg);
  void merge(const MinAngleHistogram& other);
};

/// Smallest interior angle of a triangle (degrees, physical mm); 0 for a degenerate one.
double minAngleDeg(const PointCloud& cloud, const Triangle& triangle);

struct TriangleSetReport {
  std::size_t triangles = 0;
  std::size_t nonManifoldEdges = 0;     ///< undirected edges used by more than two triangles
  std::size_t misorientedEdges = 0;     ///< directed edges used twice (neighbours disagree)
  std::size_t boundaryEdges = 0;        ///< edges used by exactly one triangle
  std::size_t nonManifoldVertices = 0;  ///< vertices whose triangles form more than one fan
                                        ///< (edge-connected around it): "bowties"
  std::size_t duplicateTriangles = 0;   ///< triangles whose vertex set appeared before
  std::size_t degenerateTriangles = 0;  ///< a repeated vertex or zero area
  std::size_t uncoveredPoints = 0;      ///< points of the given set used by no triangle
  MinAngleHistogram minAngles;
};

/// Checks @p triangles over @p cloud; coverage is counted over @p points (duplicates count once).
/// As in the mesh validators, a side whose two ends are one point is no edge, and a triangle
/// with a repeated corner belongs to no fan (it is counted as degenerate).
/// Precondition: every vertex id is a point of @p cloud.
TriangleSetReport checkTriangles(const PointCloud& cloud, std::span<const Triangle> triangles,
                                 std::span<const PointId> points);

}  // namespace fm
