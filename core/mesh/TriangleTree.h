#pragma once
/// @file TriangleTree.h
/// A bounding-box tree over the triangles of a surface, for exact closest-point queries.
#include "core/mesh/TriangleSoup.h"

#include <cstdint>
#include <span>
#include <vector>

namespace fm {

/// The point of triangle (a, b, c) closest to @p p (Ericson, Real-Time Collision Detection 5.1.5).
/// A degenerate triangle is treated as the union of its sides.
Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

/// Closest-point queries against a fixed set of triangles. Holds views of @p positions and
/// @p triangles: both must outlive the tree and stay unchanged.
class TriangleTree {
 public:
  /// @param positions  vertex positions (mm)
  /// @param triangles  indices into @p positions; at least one triangle
  TriangleTree(std::span<const Vec3> positions, std::span<const Triangle> triangles);

  struct Hit {
    Vec3 point;                ///< closest point on the surface (mm)
    double distance = 0;       ///< |query - point| (mm)
    std::size_t triangle = 0;  ///< index of the triangle it lies on
  };

  /// The exact closest point of the surface to @p p (ties: any of the closest triangles).
  Hit nearest(const Vec3& p) const;

 private:
  struct Node {
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
    std::uint32_t first = 0, count = 0;  ///< leaf: triangles order_[first, first + count)
    std::uint32_t left = 0, right = 0;   ///< inner node (count == 0): children
  };
  std::uint32_t build(std::uint32_t first, std::uint32_t count);

  std::span<const Vec3> positions_;
  std::span<const Triangle> triangles_;
  std::vector<std::uint32_t> order_;
  std::vector<Vec3> centroids_;
  std::vector<Node> nodes_;
};

}  // namespace fm
