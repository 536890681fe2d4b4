#pragma once
/// @file Validate.h
/// Exact validators of a triangle surface: what every test and every report uses to say whether
/// a fragment mesh is closed, manifold, oriented, free of self-intersections and made of contour
/// points only. Counts are exact (integer topology, exact predicates); volume and area are sums
/// in long double.
///
/// Surfaces are given as a TriangleSoup over a vertex array (`positions`, mm): a PointCloud's
/// points, or any std::vector<Vec3>. Preconditions of every function: each triangle index is
/// < positions.size() (validate() checks this first and reports out-of-range ids instead).
#include "core/mesh/CrossingMemo.h"
#include "core/mesh/EdgeTable.h"
#include "core/mesh/MeshTypes.h"
#include "core/mesh/TriangleSoup.h"

#include <cstddef>
#include <span>
#include <vector>

namespace fm {

/// The edge defects of one edge table, for callers that need several of them at once.
struct EdgeCounts {
  std::size_t boundary = 0;      ///< edges of one triangle
  std::size_t nonManifold = 0;   ///< edges of three or more
  std::size_t inconsistent = 0;  ///< edges of two triangles traversing it the same way
};
EdgeCounts countEdges(const EdgeTable& table);

/// Edges used by exactly one triangle (an open mesh has them along its holes).
std::size_t countBoundaryEdges(std::span<const Triangle> triangles);

/// Edges used by three or more triangles.
std::size_t countNonManifoldEdges(std::span<const Triangle> triangles);

/// Vertices whose incident triangles do not form a single fan (a disk, or a half-disk on the
/// boundary): the triangles around the vertex fall into more than one group connected through
/// edges incident to the vertex, as at the apex of a bow-tie. A vertex on a non-manifold edge
/// is not counted for that edge alone (the edge is counted by countNonManifoldEdges()).
std::size_t countNonManifoldVertices(std::span<const Triangle> triangles);
/// The vertices countNonManifoldVertices() counts, ascending.
std::vector<PointId> nonManifoldVertices(std::span<const Triangle> triangles);

/// Edges used by exactly two triangles that traverse it in the same direction: the two
/// triangles disagree on which side is outside.
std::size_t countInconsistentEdges(std::span<const Triangle> triangles);

/// Triangles that repeat an index or whose corners are exactly collinear (zero area).
std::size_t countDegenerateTriangles(std::span<const Vec3> positions,
                                     std::span<const Triangle> triangles);

/// Triangles with the same three indices as an earlier triangle, in either orientation (the
/// first copy is not counted, so two identical triangles count 1).
std::size_t countDuplicateTriangles(std::span<const Triangle> triangles);
/// The same count from the edge table of @p triangles (buildEdgeTable()): linear in the table
/// where every edge has at most two uses, an edge of more costs the sort of its uses.
std::size_t countDuplicateTriangles(std::span<const Triangle> triangles, const EdgeTable& table);

/// Connected components of triangles, two triangles being connected when they share an edge.
/// Touching at a vertex only does not connect.
std::size_t countComponents(std::span<const Triangle> triangles);
/// The component (0 .. components - 1, numbered in order of first triangle) of every triangle of
/// the soup that @p table was built from, as countComponents() counts them.
std::vector<std::size_t> componentLabels(std::size_t triangleCount, const EdgeTable& table);

/// V - E + F over the used vertices, the distinct undirected edges and the triangles (2 for a
/// closed surface of genus 0).
long eulerCharacteristic(std::span<const Triangle> triangles);

/// Enclosed volume by the divergence theorem (mm^3): sum over triangles of the signed volume of
/// the tetrahedron (centroid of the vertices, a, b, c). Positive when a closed, consistently
/// oriented surface has outward normals; meaningful for closed surfaces only.
double signedVolume(std::span<const Vec3> positions, std::span<const Triangle> triangles);

/// Total triangle area (mm^2).
double surfaceArea(std::span<const Vec3> positions, std::span<const Triangle> triangles);

/// Pairs of triangles that intersect beyond the vertex or edge they share (see
/// core/mesh/SelfIntersection.h for the exact definition and what is skipped).
std::size_t countSelfIntersections(std::span<const Vec3> positions,
                                   std::span<const Triangle> triangles);

/// Used indices that name no point of @p cloud (index >= cloud.size()). For a soup every other
/// vertex is a contour point by construction.
std::size_t countVerticesOffContours(const PointCloud& cloud, std::span<const Triangle> triangles);

/// Vertices of @p mesh that are not exactly a contour point of @p cloud: no "fm:point_id"
/// property, an id out of range, or a position that differs from the point's in any bit.
std::size_t countVerticesOffContours(const PointCloud& cloud, const TriMesh& mesh);

/// Used vertices at exactly the position of another used vertex (a group of k such vertices
/// counts k - 1). Different ids at one point make a surface that touches itself there, which
/// index-based topology cannot see and a file format without indices (STL) merges.
std::size_t countCoincidentVertices(std::span<const Vec3> positions,
                                    std::span<const Triangle> triangles);

struct ValidateOptions {
  bool selfIntersections = true;  ///< run the (slowest) self-intersection test

  bool operator==(const ValidateOptions&) const = default;
};

/// Everything the validators say about one surface.
struct MeshReport {
  bool closed = false;    ///< has triangles and no boundary edge
  bool manifold = false;  ///< no non-manifold edge or vertex
  /// Closed, manifold, consistently oriented, and every component encloses a positive volume.
  /// (A cavity shell facing inward would fail this; FragMesh meshes have none, since inner
  /// contours are dropped.)
  bool outward = false;
  std::size_t boundaryEdges = 0;
  std::size_t nonManifoldEdges = 0;
  std::size_t nonManifoldVertices = 0;
  std::size_t inconsistentEdges = 0;
  std::size_t degenerate = 0;
  std::size_t duplicates = 0;
  std::size_t selfIntersections = 0;  ///< 0 when not computed (see selfIntersectionsChecked)
  bool selfIntersectionsChecked = false;
  std::size_t components = 0;
  std::size_t invertedComponents = 0;  ///< components whose own signed volume is <= 0
  long euler = 0;
  double volumeMm3 = 0;  ///< signed; positive for an outward closed mesh
  double areaMm2 = 0;
  std::size_t verticesOffContours = 0;
  std::size_t coincidentVertices = 0;  ///< see countCoincidentVertices()
  std::size_t vertices = 0;            ///< distinct vertices used by the triangles
  std::size_t triangles = 0;

  /// Closed, manifold, outward, and without degenerate, duplicate or intersecting triangles,
  /// vertices off contours or coincident vertices: the promise FragMesh makes for every
  /// fragment mesh.
  bool valid() const {
    return closed && manifold && outward && degenerate == 0 && duplicates == 0 &&
           selfIntersections == 0 && verticesOffContours == 0 && coincidentVertices == 0;
  }
};

/// Validates a soup over a plain vertex array; verticesOffContours counts indices out of range
/// (those triangles are left out of the geometric measures).
/// @p crossings, when given, answers the crossing search from the pairs it holds (the answer
/// is the same, CrossingMemo.h) and becomes the memo of this soup (when the search runs:
/// ValidateOptions::selfIntersections).
MeshReport validate(std::span<const Vec3> positions, const TriangleSoup& soup,
                    const ValidateOptions& options = {}, CrossingMemo* crossings = nullptr);

/// Validates the engine's soup over the points of @p cloud.
MeshReport validate(const PointCloud& cloud, const TriangleSoup& soup,
                    const ValidateOptions& options = {}, CrossingMemo* crossings = nullptr);

/// Validates an OpenMesh mesh built by toOpenMesh() (and perhaps changed since): geometry from
/// the mesh's own positions, vertices off contours checked against @p cloud.
MeshReport validate(const PointCloud& cloud, const TriMesh& mesh,
                    const ValidateOptions& options = {});

}  // namespace fm
