#include "core/mesh/MeshConversion.h"

#include "core/mesh/Validate.h"
#include "tests/mesh/MeshFixtures.h"

#include <gtest/gtest.h>

namespace fm {
namespace {

using test::cloudOf;
using test::Surface;

TEST(Conversion, CubeKeepsIdsSlicesConesAndSteps) {
  Surface s = test::cube();
  for (std::size_t i = 0; i < s.soup.size(); ++i) {
    s.soup.cone[i] = static_cast<int>(i % 8);
    s.soup.step[i] = static_cast<int>(100 + i);
  }
  // Extra points the soup does not use must not become vertices.
  std::vector<Vec3> points = s.points;
  points.push_back(Vec3(50, 50, 50));
  const PointCloud cloud = cloudOf(points);

  TriMesh mesh = toOpenMesh(cloud, s.soup);
  EXPECT_EQ(8u, mesh.n_vertices());
  EXPECT_EQ(12u, mesh.n_faces());
  EXPECT_EQ(18u, mesh.n_edges());
  auto ids = pointIdProperty(mesh);
  auto slices = sliceProperty(mesh);
  for (auto v : mesh.vertices()) {
    EXPECT_EQ(cloud[ids[v]].position, toVec3(mesh.point(v)));
    EXPECT_EQ(cloud[ids[v]].slice, slices[v]);
  }
  auto cone = coneProperty(mesh);
  auto step = stepProperty(mesh);
  for (auto f : mesh.faces()) {
    EXPECT_EQ(f.idx() % 8, cone[f]);
    EXPECT_EQ(100 + f.idx(), step[f]);
    // Orientation is kept: the face normal points away from the cube's centre.
    const Vec3 centre =
        (toVec3(mesh.point(f.halfedge().to())) + toVec3(mesh.point(f.halfedge().next().to())) +
         toVec3(mesh.point(f.halfedge().from()))) /
        3;
    EXPECT_GT(toVec3(mesh.normal(f)).dot(centre - Vec3(1, 1, 1)), 0);
  }
  const MeshReport r = validate(cloud, mesh);
  EXPECT_TRUE(r.valid());
  EXPECT_EQ(0u, r.verticesOffContours);
  EXPECT_DOUBLE_EQ(8.0, r.volumeMm3);
}

TEST(Conversion, PropertiesSurviveACopyAndAreReadableFromAConstMesh) {
  const Surface s = test::tetrahedron();
  const TriMesh mesh = toOpenMesh(cloudOf(s.points), s.soup);
  const TriMesh copy = mesh;
  auto ids = viewProperty<OpenMesh::VertexHandle, PointId>(copy, prop::kPointId);
  for (auto v : copy.vertices()) EXPECT_EQ(static_cast<PointId>(v.idx()), ids[v]);
  EXPECT_TRUE((hasMeshProperty<OpenMesh::FaceHandle, int>(copy, prop::kCone)));
  const MeshArrays arrays = fromOpenMesh(copy);
  EXPECT_EQ(s.soup.triangles, arrays.soup.triangles);
  EXPECT_EQ(std::vector<int>(4, -1), arrays.soup.cone);
}

TEST(Conversion, RefusesNonManifoldSoups) {
  const std::vector<Vec3> points = {Vec3(0, 0, 0), Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(-1, 0.5, 0),
                                    Vec3(-1, -0.5, 0)};
  const PointCloud cloud = cloudOf(points);
  EXPECT_THROW(toOpenMesh(cloud, test::soupOf({{0, 1, 2}, {1, 0, 3}, {0, 1, 4}})), InputError);
  EXPECT_THROW(toOpenMesh(cloud, test::soupOf({{0, 2, 3}, {0, 4, 1}})), InputError);  // bow-tie
  EXPECT_THROW(toOpenMesh(cloud, test::soupOf({{0, 1, 2}, {0, 1, 3}})), InputError);  // flipped
  EXPECT_THROW(toOpenMesh(cloud, test::soupOf({{0, 1, 9}})), InputError);  // id out of range
  try {
    toOpenMesh(cloud, test::soupOf({{0, 1, 2}, {1, 0, 3}, {0, 1, 4}}));
  } catch (const InputError& e) {
    EXPECT_NE(std::string::npos, std::string(e.what()).find("1 non-manifold edges"));
  }
}

TEST(Conversion, MovedVertexIsOffContours) {
  const Surface s = test::octahedron();
  const PointCloud cloud = cloudOf(s.points);
  TriMesh mesh = toOpenMesh(cloud, s.soup);
  EXPECT_EQ(0u, countVerticesOffContours(cloud, mesh));
  const auto v = OpenMesh::VertexHandle(2);
  TriMesh::Point p = mesh.point(v);
  p[0] = std::nextafter(p[0], 10.0);  // one ulp is enough to leave the contour
  mesh.set_point(v, p);
  EXPECT_EQ(1u, countVerticesOffContours(cloud, mesh));
  const MeshReport r = validate(cloud, mesh);
  EXPECT_EQ(1u, r.verticesOffContours);
  EXPECT_FALSE(r.valid());
  EXPECT_TRUE(r.closed);
  EXPECT_DOUBLE_EQ(36.0, validate(cloud, s.soup).volumeMm3);
}

TEST(Conversion, MeshWithoutPointIdsIsAllOffContours) {
  const Surface s = test::tetrahedron();
  TriMesh mesh;
  std::vector<OpenMesh::VertexHandle> v;
  for (const Vec3& p : s.points) v.push_back(mesh.add_vertex(toPoint(p)));
  for (const Triangle& t : s.soup.triangles) mesh.add_face(v[t[0]], v[t[1]], v[t[2]]);
  EXPECT_EQ(4u, countVerticesOffContours(cloudOf(s.points), mesh));
}

}  // namespace
}  // namespace fm
