#pragma once
/// @file HalfEdgeGuard.h
/// The sewing stage's manifold guard: the directed edges (half-edges) of the triangles added so
/// far. A consistently oriented 2-manifold uses every half-edge at most once, so a batch of
/// triangles is accepted only when none of its half-edges is already in use (by the mesh or by
/// another triangle of the batch). A refused batch leaves a hole for a later stage instead of a
/// non-manifold or misoriented edge.
#include "core/geometry/PointCloud.h"
#include "core/mesh/TriangleSoup.h"

#include <algorithm>
#include <boost/container/small_vector.hpp>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace fm {

class HalfEdgeGuard {
 public:
  /// True when a -> b is used by an accepted triangle.
  bool has(PointId a, PointId b) const {
    const Vertex* v = find(a);
    return v && std::find(v->heads.begin(), v->heads.end(), b) != v->heads.end();
  }
  /// True when the undirected edge {a, b} is used in either direction.
  bool hasEdge(PointId a, PointId b) const { return has(a, b) || has(b, a); }
  /// Accepts the whole batch (returns true) or nothing (returns false). A triangle repeating a
  /// vertex, or over the same three vertices as an accepted one (a flat double cover), is
  /// refused.
  bool tryAdd(std::span<const Triangle> batch);
  /// Removes accepted triangles (undo).
  void remove(std::span<const Triangle> batch);

 private:
  // Per vertex, the heads of its used half-edges and (for the smallest corner of each accepted
  // triangle) the two others, sorted. Vertex degrees are small, so a scan of one short list
  // beats hashing every edge; ids are dense (contour point ids), so the lists are indexed. The
  // lists hold a usual vertex's entries in place (a contour point has 4-6 neighbours): a
  // sewing of 100 k points otherwise made and freed half a million small heap blocks.
  struct Vertex {
    boost::container::small_vector<PointId, 6> heads;
    boost::container::small_vector<std::pair<PointId, PointId>, 3> triangles;
  };
  const Vertex* find(PointId a) const { return a < vertices_.size() ? &vertices_[a] : nullptr; }
  Vertex& at(PointId a);
  bool hasTriangle(Triangle sorted) const;
  void unlink(PointId a, PointId b);
  static Triangle sorted(Triangle t);
  std::vector<Vertex> vertices_;
  /// The half-edges tryAdd() has linked so far, to unlink on refusal: kept between calls, so a
  /// batch of one triangle (every patch triangle) allocates nothing.
  std::vector<std::pair<PointId, PointId>> added_;
};

}  // namespace fm
