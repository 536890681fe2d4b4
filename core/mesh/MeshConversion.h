#pragma once
/// @file MeshConversion.h
/// Between the engine's triangle soup and the OpenMesh mesh that export and the viewer use.
#include "core/mesh/MeshTypes.h"
#include "core/mesh/TriangleSoup.h"

#include <vector>

namespace fm {

/// Builds the halfedge mesh of @p soup over @p cloud: one vertex per point the soup uses, in
/// increasing PointId order, carrying its PointId ("fm:point_id") and slice ("fm:slice") and
/// placed exactly at the point's position; one face per triangle, in soup order, carrying its
/// cone ("fm:cone") and sewing step ("fm:step"), -1 where the soup has none. Face normals are
/// computed.
/// @throws InputError when the soup cannot be a halfedge mesh: an id out of range, a triangle
///   repeating an index, a non-manifold edge or vertex, two triangles traversing an edge in the
///   same direction, or cone/step arrays of the wrong length. The message gives the counts
///   (see core/mesh/Validate.h for their definitions).
TriMesh toOpenMesh(const PointCloud& cloud, const TriangleSoup& soup);

/// A mesh as plain arrays: vertex i of the arrays is the mesh's vertex of index i.
struct MeshArrays {
  std::vector<Vec3> positions;    ///< mm, as stored in the mesh
  TriangleSoup soup;              ///< faces in index order (deleted ones skipped); cone/step -1
                                  ///< when the mesh has no such property
  std::vector<PointId> pointIds;  ///< per vertex; empty when the mesh has no "fm:point_id"
  std::vector<int> slices;        ///< per vertex; empty when the mesh has no "fm:slice"
};

/// The used points of @p soup as plain arrays, renumbered 0.. in increasing PointId order, with
/// their PointIds and slices; works for any soup, manifold or not (e.g. to export a mesh that
/// failed validation for inspection).
/// @throws InputError when a triangle names a point that @p cloud does not have.
MeshArrays arraysOf(const PointCloud& cloud, const TriangleSoup& soup);

/// Flattens @p mesh (triangles only; a non-triangle face is fanned from its first vertex).
MeshArrays fromOpenMesh(const TriMesh& mesh);

}  // namespace fm
