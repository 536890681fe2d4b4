#pragma once
/// @file HalfEdgeGuard.h
/// The sewing stage's manifold guard: the directed edges (half-edges) of the triangles added so
/// far. A consistently oriented 2-manifold uses every half-edge at most once, so a batch of
/// triangles is accepted only when none of its half-edges is already in use (by the mesh or by
/// another triangle of the batch). A refused batch leaves a hole for a later stage instead of a
/// non-manifold or misoriented edge.
#include "core/geometry/PointCloud.h"
#include "core/mesh/TriangleSoup.h"

#include <cstdint>
#include <span>
#include <unordered_set>

namespace fm {

class HalfEdgeGuard {
 public:
  /// True when a -> b is used by an accepted triangle.
  bool has(PointId a, PointId b) const { return used_.count(key(a, b)) != 0; }
  /// True when the undirected edge {a, b} is used in either direction.
  bool hasEdge(PointId a, PointId b) const { return has(a, b) || has(b, a); }
  /// Accepts the whole batch (returns true) or nothing (returns false). A triangle repeating a
  /// vertex, or over the same three vertices as an accepted one (a flat double cover), is
  /// refused.
  bool tryAdd(std::span<const Triangle> batch);
  /// Removes accepted triangles (undo).
  void remove(std::span<const Triangle> batch);

 private:
  static std::uint64_t key(PointId a, PointId b) {
    return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint64_t>(b);
  }
  struct TripleHash {
    std::size_t operator()(const Triangle& t) const {
      return std::hash<std::uint64_t>()((static_cast<std::uint64_t>(t[0]) * 0x9E3779B97F4A7C15ull) ^
                                        (static_cast<std::uint64_t>(t[1]) << 21) ^ t[2]);
    }
  };
  static Triangle sorted(Triangle t);
  std::unordered_set<std::uint64_t> used_;
  std::unordered_set<Triangle, TripleHash> triangles_;  ///< vertex sets, sorted
};

}  // namespace fm
