#pragma once
/// @file MeshTypes.h
/// The one OpenMesh mesh type of FragMesh and the names of the properties every stage attaches
/// to it. Traits are defined here once so that patches, sewing, export and the viewer all agree on
/// the point type (double, mm, LPS) and on what a vertex or a face carries.
#include "core/geometry/Error.h"
#include "core/geometry/PointCloud.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/Utils/PropertyManager.hh>

#include <string>

namespace fm {

/// Points in double precision: contour points sit on CT grids, and rounding them to float would
/// break "vertices are exactly contour points".
struct MeshTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;   ///< mm, LPS
  using Normal = OpenMesh::Vec3d;  ///< unit, outward for a correctly oriented closed mesh
  VertexAttributes(OpenMesh::Attributes::Status);
  FaceAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::Normal);
  EdgeAttributes(OpenMesh::Attributes::Status);
};

using TriMesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;

/// Names of the persistent properties. They are named (not anonymous) so that they survive
/// copies of the mesh and can be found by any stage without passing handles around.
namespace prop {
inline constexpr const char* kPointId = "fm:point_id";  ///< vertex: PointId of its contour point
inline constexpr const char* kSlice = "fm:slice";       ///< vertex: slice index k
inline constexpr const char* kCone = "fm:cone";         ///< face: tetra-tree cone id (-1: none)
inline constexpr const char* kStep = "fm:step";         ///< face: sewing step id (-1: none)
}  // namespace prop

/// Writable handles on the named properties; each creates the property when absent and leaves
/// it on the mesh afterwards (its lifetime is the mesh's).
inline OpenMesh::VProp<PointId> pointIdProperty(TriMesh& mesh) {
  return OpenMesh::VProp<PointId>(mesh, prop::kPointId);
}
inline OpenMesh::VProp<int> sliceProperty(TriMesh& mesh) {
  return OpenMesh::VProp<int>(mesh, prop::kSlice);
}
inline OpenMesh::FProp<int> coneProperty(TriMesh& mesh) {
  return OpenMesh::FProp<int>(mesh, prop::kCone);
}
inline OpenMesh::FProp<int> stepProperty(TriMesh& mesh) {
  return OpenMesh::FProp<int>(mesh, prop::kStep);
}

/// True when @p mesh carries the named property @p name on elements of type @p Handle with
/// values of type @p T.
template <typename Handle, typename T>
bool hasMeshProperty(const TriMesh& mesh, const char* name) {
  return OpenMesh::hasProperty<Handle, T>(mesh, name);
}

/// Read-only access to a named property of a const mesh.
/// @throws InputError when the mesh lacks it (a mesh that did not come from toOpenMesh()).
template <typename Handle, typename T>
OpenMesh::ConstPropertyViewer<typename OpenMesh::HandleToPropHandle<Handle, T>::type> viewProperty(
    const TriMesh& mesh, const char* name) {
  typename OpenMesh::HandleToPropHandle<Handle, T>::type handle;
  if (!mesh.get_property_handle(handle, name)) {
    throw InputError(std::string("the mesh has no property \"") + name +
                     "\"; build it with fm::toOpenMesh so that it keeps its contour points");
  }
  return {mesh, handle};
}

inline Vec3 toVec3(const TriMesh::Point& p) {
  return {p[0], p[1], p[2]};
}
inline TriMesh::Point toPoint(const Vec3& v) {
  return {v.x(), v.y(), v.z()};
}

}  // namespace fm
