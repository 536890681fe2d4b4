#pragma once
/// @file TriangleSoup.h
/// The engine's mesh before it becomes an OpenMesh mesh: triangles as triples of vertex indices.
/// The validators run on this form because OpenMesh refuses non-manifold input (add_face rejects
/// complex edges), and a validator must be able to count exactly what it would refuse.
#include "core/geometry/PointCloud.h"

#include <algorithm>
#include <array>
#include <span>
#include <vector>

namespace fm {

/// Three vertex indices, counter-clockwise seen from outside.
using Triangle = std::array<PointId, 3>;

/// Triangles over a vertex array: a PointCloud (indices are PointIds) or any std::vector<Vec3>.
/// `cone` and `step` are either empty or have one entry per triangle (-1 for "none").
struct TriangleSoup {
  std::vector<Triangle> triangles;
  std::vector<int> cone;  ///< tetra-tree cone that produced the triangle
  std::vector<int> step;  ///< sewing step that produced the triangle

  std::size_t size() const { return triangles.size(); }

  /// Appends one triangle with its provenance; keeps `cone` and `step` aligned when in use.
  void add(const Triangle& t, int coneId = -1, int stepId = -1) {
    triangles.push_back(t);
    cone.push_back(coneId);
    step.push_back(stepId);
  }
};

/// The largest index @p triangles use (0 when there are none).
inline PointId maxPointId(std::span<const Triangle> triangles) {
  PointId maxId = 0;
  for (const Triangle& t : triangles) maxId = std::max({maxId, t[0], t[1], t[2]});
  return maxId;
}

/// True when an array over every id up to @p maxId (maxPointId) is not much larger than the
/// triangles' corners: the validators then bucket by id in one pass instead of sorting.
inline bool idsAreDense(std::span<const Triangle> triangles, PointId maxId) {
  return maxId <= 3 * triangles.size() + 64;
}

/// Triangles relabelled over dense ids: `ids` are their corners' ids, sorted, each once, and
/// `triangles[t][k]` is the position of the original corner in `ids`. The relabelling keeps the
/// ids' order, so sorted corners, edge directions and "lower end" stay what they were.
struct DenseTriangles {
  std::vector<PointId> ids;
  std::vector<Triangle> triangles;
};

/// @p triangles over dense ids (DenseTriangles): tables indexed by id then cost the number of
/// corners, not the largest id (a patch's ids are spread over the whole cloud).
inline DenseTriangles withDenseIds(std::span<const Triangle> triangles) {
  DenseTriangles out;
  out.ids.reserve(3 * triangles.size());
  for (const Triangle& t : triangles) out.ids.insert(out.ids.end(), t.begin(), t.end());
  std::sort(out.ids.begin(), out.ids.end());
  out.ids.erase(std::unique(out.ids.begin(), out.ids.end()), out.ids.end());
  out.triangles.resize(triangles.size());
  for (std::size_t i = 0; i < triangles.size(); ++i)
    for (int k = 0; k < 3; ++k)
      out.triangles[i][k] = static_cast<PointId>(
          std::lower_bound(out.ids.begin(), out.ids.end(), triangles[i][k]) - out.ids.begin());
  return out;
}

/// Whether @p a, whose three corners are distinct, and @p b have the same corners (in any order):
/// each of a's is one of b's. No sort: the crossing searches ask it of every candidate pair.
inline bool sameCorners(const Triangle& a, const Triangle& b) {
  for (PointId v : a)
    if (v != b[0] && v != b[1] && v != b[2]) return false;
  return true;
}

/// The positions of a point cloud, for the functions that take plain vertex arrays.
inline std::vector<Vec3> positionsOf(const PointCloud& cloud) {
  std::vector<Vec3> out;
  out.reserve(cloud.size());
  for (const ContourPoint& p : cloud.points) out.push_back(p.position);
  return out;
}

}  // namespace fm
