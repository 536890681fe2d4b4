#include "core/mesh/MeshConversion.h"

#include "core/geometry/Error.h"
#include "core/mesh/EdgeTable.h"
#include "core/mesh/Validate.h"

#include <algorithm>
#include <string>

namespace fm {
namespace {

// OpenMesh's add_face refuses these cases one face at a time and leaves a half-built mesh;
// refusing the whole soup up front gives one message with all counts.
void requireHalfedgeSoup(const PointCloud& cloud, const TriangleSoup& soup) {
  const std::size_t n = soup.size();
  if ((!soup.cone.empty() && soup.cone.size() != n) ||
      (!soup.step.empty() && soup.step.size() != n)) {
    throw InputError("triangle soup: cone/step arrays do not match the " + std::to_string(n) +
                     " triangles");
  }
  const std::size_t offContours = countVerticesOffContours(cloud, soup.triangles);
  const std::size_t repeated = static_cast<std::size_t>(std::count_if(
      soup.triangles.begin(), soup.triangles.end(),
      [](const Triangle& t) { return t[0] == t[1] || t[1] == t[2] || t[0] == t[2]; }));
  const std::size_t nmEdges = countNonManifoldEdges(soup.triangles);
  const std::size_t nmVertices = countNonManifoldVertices(soup.triangles);
  const std::size_t inconsistent = countInconsistentEdges(soup.triangles);
  if (offContours + repeated + nmEdges + nmVertices + inconsistent == 0) return;
  throw InputError(
      "triangle soup is not a manifold oriented surface: " + std::to_string(offContours) +
      " point ids out of range, " + std::to_string(repeated) + " triangles repeating a vertex, " +
      std::to_string(nmEdges) + " non-manifold edges, " + std::to_string(nmVertices) +
      " non-manifold vertices, " + std::to_string(inconsistent) + " inconsistently oriented edges");
}

}  // namespace

TriMesh toOpenMesh(const PointCloud& cloud, const TriangleSoup& soup) {
  requireHalfedgeSoup(cloud, soup);
  std::vector<PointId> used;
  used.reserve(soup.size() * 3);
  for (const Triangle& t : soup.triangles) used.insert(used.end(), t.begin(), t.end());
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());

  TriMesh mesh;
  mesh.reserve(used.size(), soup.size() * 3 / 2, soup.size());
  auto pointId = pointIdProperty(mesh);
  auto slice = sliceProperty(mesh);
  auto cone = coneProperty(mesh);
  auto step = stepProperty(mesh);
  std::vector<OpenMesh::VertexHandle> handle(cloud.size());
  for (PointId id : used) {
    const auto v = mesh.add_vertex(toPoint(cloud[id].position));
    pointId[v] = id;
    slice[v] = cloud[id].slice;
    handle[id] = v;
  }
  for (std::size_t i = 0; i < soup.size(); ++i) {
    const Triangle& t = soup.triangles[i];
    const auto f = mesh.add_face(handle[t[0]], handle[t[1]], handle[t[2]]);
    if (!f.is_valid()) {
      throw InputError("triangle soup: OpenMesh refused triangle " + std::to_string(i) + " (" +
                       std::to_string(t[0]) + ", " + std::to_string(t[1]) + ", " +
                       std::to_string(t[2]) + ")");
    }
    cone[f] = soup.cone.empty() ? -1 : soup.cone[i];
    step[f] = soup.step.empty() ? -1 : soup.step[i];
  }
  mesh.update_face_normals();
  return mesh;
}

MeshArrays arraysOf(const PointCloud& cloud, const TriangleSoup& soup) {
  if (countVerticesOffContours(cloud, soup.triangles) > 0) {
    throw InputError("triangle soup names points that the point cloud does not have");
  }
  MeshArrays out;
  std::vector<PointId> local(cloud.size(), 0);
  std::vector<bool> used(cloud.size(), false);
  for (const Triangle& t : soup.triangles) {
    for (PointId id : t) used[id] = true;
  }
  for (PointId id = 0; id < cloud.size(); ++id) {
    if (!used[id]) continue;
    local[id] = static_cast<PointId>(out.positions.size());
    out.positions.push_back(cloud[id].position);
    out.pointIds.push_back(id);
    out.slices.push_back(cloud[id].slice);
  }
  for (std::size_t i = 0; i < soup.size(); ++i) {
    const Triangle& t = soup.triangles[i];
    out.soup.add({local[t[0]], local[t[1]], local[t[2]]}, soup.cone.empty() ? -1 : soup.cone[i],
                 soup.step.empty() ? -1 : soup.step[i]);
  }
  return out;
}

MeshArrays fromOpenMesh(const TriMesh& mesh) {
  MeshArrays out;
  out.positions.reserve(mesh.n_vertices());
  for (std::size_t i = 0; i < mesh.n_vertices(); ++i) {
    out.positions.push_back(toVec3(mesh.point(OpenMesh::VertexHandle(static_cast<int>(i)))));
  }
  if (hasMeshProperty<OpenMesh::VertexHandle, PointId>(mesh, prop::kPointId)) {
    auto ids = viewProperty<OpenMesh::VertexHandle, PointId>(mesh, prop::kPointId);
    for (std::size_t i = 0; i < mesh.n_vertices(); ++i) {
      out.pointIds.push_back(ids[OpenMesh::VertexHandle(static_cast<int>(i))]);
    }
  }
  if (hasMeshProperty<OpenMesh::VertexHandle, int>(mesh, prop::kSlice)) {
    auto slices = viewProperty<OpenMesh::VertexHandle, int>(mesh, prop::kSlice);
    for (std::size_t i = 0; i < mesh.n_vertices(); ++i) {
      out.slices.push_back(slices[OpenMesh::VertexHandle(static_cast<int>(i))]);
    }
  }
  // Handles looked up once: a lookup by name is a string search over all face properties.
  OpenMesh::FPropHandleT<int> coneHandle, stepHandle;
  const bool hasCone = mesh.get_property_handle(coneHandle, prop::kCone);
  const bool hasStep = mesh.get_property_handle(stepHandle, prop::kStep);
  for (auto f : mesh.faces()) {
    std::vector<PointId> corners;
    for (auto v : f.vertices()) corners.push_back(static_cast<PointId>(v.idx()));
    const int coneId = hasCone ? mesh.property(coneHandle, f) : -1;
    const int stepId = hasStep ? mesh.property(stepHandle, f) : -1;
    for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
      out.soup.add({corners[0], corners[k], corners[k + 1]}, coneId, stepId);
    }
  }
  return out;
}

}  // namespace fm
