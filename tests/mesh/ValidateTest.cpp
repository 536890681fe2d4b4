#include "core/mesh/Validate.h"

#include "tests/mesh/MeshFixtures.h"

#include <gtest/gtest.h>

namespace fm {
namespace {

using test::cube;
using test::soupOf;
using test::Surface;
using test::tetrahedron;

MeshReport report(const Surface& s) {
  return validate(s.points, s.soup);
}

TEST(Validate, TetrahedronIsClosedManifoldOutward) {
  const MeshReport r = report(tetrahedron());
  EXPECT_TRUE(r.closed);
  EXPECT_TRUE(r.manifold);
  EXPECT_TRUE(r.outward);
  EXPECT_TRUE(r.valid());
  EXPECT_EQ(0u, r.boundaryEdges);
  EXPECT_EQ(0u, r.nonManifoldEdges);
  EXPECT_EQ(0u, r.nonManifoldVertices);
  EXPECT_EQ(0u, r.inconsistentEdges);
  EXPECT_EQ(0u, r.degenerate);
  EXPECT_EQ(0u, r.duplicates);
  EXPECT_TRUE(r.selfIntersectionsChecked);
  EXPECT_EQ(0u, r.selfIntersections);
  EXPECT_EQ(1u, r.components);
  EXPECT_EQ(2, r.euler);
  EXPECT_EQ(4u, r.vertices);
  EXPECT_EQ(4u, r.triangles);
  EXPECT_DOUBLE_EQ(36.0, r.volumeMm3);
  EXPECT_NEAR(54.0 + 18.0 * std::sqrt(3.0), r.areaMm2, 1e-12);
}

TEST(Validate, CubeIsClosedManifoldOutward) {
  const MeshReport r = report(cube());
  EXPECT_TRUE(r.valid());
  EXPECT_EQ(2, r.euler);
  EXPECT_EQ(8u, r.vertices);
  EXPECT_EQ(12u, r.triangles);
  EXPECT_EQ(1u, r.components);
  EXPECT_EQ(0u, r.selfIntersections);  // adjacent and coplanar neighbours do not intersect
  EXPECT_DOUBLE_EQ(8.0, r.volumeMm3);
  EXPECT_DOUBLE_EQ(24.0, r.areaMm2);
}

TEST(Validate, RemovedFaceLeavesThreeBoundaryEdges) {
  for (Surface s : {tetrahedron(), cube()}) {
    s.soup.triangles.pop_back();
    const MeshReport r = report(s);
    EXPECT_EQ(3u, r.boundaryEdges);
    EXPECT_FALSE(r.closed);
    EXPECT_FALSE(r.outward);
    EXPECT_TRUE(r.manifold);
    EXPECT_EQ(0u, r.inconsistentEdges);
    EXPECT_EQ(1, r.euler);
  }
}

TEST(Validate, FlippedFaceGivesThreeInconsistentEdges) {
  for (Surface s : {tetrahedron(), cube()}) {
    std::swap(s.soup.triangles[0][1], s.soup.triangles[0][2]);
    const MeshReport r = report(s);
    EXPECT_EQ(3u, r.inconsistentEdges);
    EXPECT_TRUE(r.closed);
    EXPECT_FALSE(r.outward);
    EXPECT_EQ(0u, r.boundaryEdges);
  }
}

TEST(Validate, InsideOutMeshIsNotOutward) {
  Surface s = tetrahedron();
  for (Triangle& t : s.soup.triangles) std::swap(t[1], t[2]);
  const MeshReport r = report(s);
  EXPECT_EQ(0u, r.inconsistentEdges);
  EXPECT_TRUE(r.closed);
  EXPECT_FALSE(r.outward);
  EXPECT_DOUBLE_EQ(-36.0, r.volumeMm3);
}

TEST(Validate, BowTieVertexIsNonManifold) {
  const std::vector<Vec3> points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(-1, 0, 0),
                                    Vec3(0, -1, 0)};
  const MeshReport r = validate(points, soupOf({{0, 1, 2}, {0, 3, 4}}));
  EXPECT_EQ(1u, r.nonManifoldVertices);
  EXPECT_EQ(0u, r.nonManifoldEdges);
  EXPECT_EQ(6u, r.boundaryEdges);
  EXPECT_EQ(2u, r.components);
  EXPECT_FALSE(r.manifold);
  EXPECT_EQ(0u, r.selfIntersections);
}

TEST(Validate, PinchedVerticesWithSparseIds) {
  // Ids far beyond the triangle count (a soup over a few points of a large cloud) take the
  // ranked path; the pinched vertex comes back under its own id.
  const std::vector<Triangle> bowTie = {{7, 1000000, 2000000}, {7, 3000000, 4000000}};
  EXPECT_EQ(std::vector<PointId>{7}, nonManifoldVertices(bowTie));
  const std::vector<Triangle> fan = {{5, 900000, 800000}, {5, 800000, 700000}};
  EXPECT_TRUE(nonManifoldVertices(fan).empty());
}

TEST(Validate, TwoClosedTetrahedraOnOneVertexAreNonManifold) {
  // The second tetrahedron is the first mirrored through vertex 0: they touch at that point only.
  Surface s = tetrahedron();
  s.points.insert(s.points.end(), {Vec3(-6, 0, 0), Vec3(0, -6, 0), Vec3(0, 0, -6)});
  for (Triangle t : tetrahedron().soup.triangles) {
    for (PointId& v : t) v = v == 0 ? 0 : v + 3;
    std::swap(t[1], t[2]);  // mirroring flips orientation
    s.soup.add(t);
  }
  const MeshReport r = report(s);
  EXPECT_TRUE(r.closed);
  EXPECT_EQ(1u, r.nonManifoldVertices);
  EXPECT_EQ(2u, r.components);
  EXPECT_EQ(0u, r.selfIntersections);
  EXPECT_EQ(3, r.euler);  // 7 - 12 + 8
  EXPECT_DOUBLE_EQ(72.0, r.volumeMm3);
}

TEST(Validate, TouchingAtAPointWithTwoIdsIsCoincidentAndIntersecting) {
  // As TwoClosedTetrahedraOnOneVertex, but the common point has an id in each: the ids say
  // manifold, the geometry says the surface touches itself.
  Surface s = tetrahedron();
  s.points.insert(s.points.end(), {Vec3(0, 0, 0), Vec3(-6, 0, 0), Vec3(0, -6, 0), Vec3(0, 0, -6)});
  for (Triangle t : tetrahedron().soup.triangles) {
    for (PointId& v : t) v += 4;
    std::swap(t[1], t[2]);
    s.soup.add(t);
  }
  const MeshReport r = report(s);
  EXPECT_TRUE(r.manifold);
  EXPECT_EQ(1u, r.coincidentVertices);
  EXPECT_EQ(8u, r.vertices);
  EXPECT_EQ(9u, r.selfIntersections);  // each of 3 faces at one apex touches 3 at the other
  EXPECT_FALSE(r.valid());
  EXPECT_EQ(0u, report(tetrahedron()).coincidentVertices);
}

TEST(Validate, ThreeTrianglesOnOneEdge) {
  const std::vector<Vec3> points = {Vec3(0, 0, 0), Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(-1, 0.5, 0),
                                    Vec3(-1, -0.5, 0)};
  const TriangleSoup soup = soupOf({{0, 1, 2}, {1, 0, 3}, {0, 1, 4}});
  const MeshReport r = validate(points, soup);
  EXPECT_EQ(1u, r.nonManifoldEdges);
  EXPECT_EQ(0u, r.nonManifoldVertices);
  EXPECT_EQ(6u, r.boundaryEdges);
  EXPECT_EQ(1u, r.components);
  EXPECT_FALSE(r.manifold);
  EXPECT_EQ(1u, countNonManifoldEdges(soup.triangles));
}

TEST(Validate, DegenerateAndDuplicateTriangles) {
  Surface s = tetrahedron();
  s.points.push_back(Vec3(3, 3, 0));  // on the segment from 1 to 2
  s.soup.add({0, 0, 1});              // repeated vertex
  s.soup.add({1, 4, 2});              // zero area
  s.soup.add(s.soup.triangles[3]);    // same orientation
  s.soup.add({s.soup.triangles[0][0], s.soup.triangles[0][2], s.soup.triangles[0][1]});  // flipped
  const MeshReport r = report(s);
  EXPECT_EQ(2u, r.degenerate);
  EXPECT_EQ(2u, r.duplicates);
  EXPECT_EQ(2u, countDegenerateTriangles(s.points, s.soup.triangles));
  EXPECT_EQ(2u, countDuplicateTriangles(s.soup.triangles));
  EXPECT_FALSE(r.valid());
}

TEST(Validate, EveryCopyOfATriangleIsCountedOnce) {
  // Copies found through the edges they share: three of one triangle in both orientations,
  // degenerate ones with a repeated corner (their one edge), and points (no edge at all).
  const std::vector<Triangle> tris = {{0, 1, 2}, {3, 4, 5}, {2, 1, 0}, {1, 2, 0},
                                      {6, 6, 7}, {6, 7, 6}, {7, 6, 7}, {8, 8, 8},
                                      {8, 8, 8}, {9, 9, 9}, {3, 5, 4}, {0, 1, 3}};
  // 2 copies of (0 1 2), 1 of (6 6 7), 1 of (8 8 8), 1 of (3 4 5); (7 6 7) and (9 9 9) are new.
  EXPECT_EQ(5u, countDuplicateTriangles(tris));
  EXPECT_EQ(5u, countDuplicateTriangles(tris, buildEdgeTable(tris)));
  EXPECT_EQ(0u, countDuplicateTriangles(std::vector<Triangle>{{0, 1, 2}, {0, 2, 3}, {0, 3, 1}}));
  // Many copies on one edge, mixed with other triangles on it (a non-manifold fan).
  std::vector<Triangle> fan;
  for (PointId k = 0; k < 1000; ++k) {
    fan.push_back({0, 1, 2 + (k % 10)});
    fan.push_back({1, 0, 2 + (k % 7)});
  }
  EXPECT_EQ(2000u - 10u, countDuplicateTriangles(fan));
}

TEST(Validate, ComponentsConnectThroughEdgesOnly) {
  Surface s = tetrahedron();
  const Surface far = tetrahedron(Vec3(100, 0, 0));
  for (const Vec3& p : far.points) s.points.push_back(p);
  for (Triangle t : far.soup.triangles) {
    for (PointId& v : t) v += 4;
    s.soup.add(t);
  }
  const MeshReport r = report(s);
  EXPECT_EQ(2u, r.components);
  EXPECT_EQ(4, r.euler);
  EXPECT_TRUE(r.valid());
  EXPECT_DOUBLE_EQ(72.0, r.volumeMm3);
}

TEST(Validate, OneInvertedComponentIsNotOutward) {
  // A large outward tetrahedron and a small inside-out one far away: the total volume is
  // positive, yet the mesh is not outward.
  Surface s = tetrahedron();
  const Surface small = tetrahedron(Vec3(100, 0, 0));
  for (const Vec3& p : small.points)
    s.points.push_back(Vec3(100, 0, 0) + (p - Vec3(100, 0, 0)) / 2);
  for (Triangle t : small.soup.triangles) {
    for (PointId& v : t) v += 4;
    std::swap(t[1], t[2]);
    s.soup.add(t);
  }
  const MeshReport r = report(s);
  EXPECT_EQ(2u, r.components);
  EXPECT_EQ(1u, r.invertedComponents);
  EXPECT_DOUBLE_EQ(36.0 - 4.5, r.volumeMm3);
  EXPECT_TRUE(r.closed);
  EXPECT_EQ(0u, r.inconsistentEdges);
  EXPECT_FALSE(r.outward);
}

TEST(Validate, SkippingSelfIntersectionsSaysSo) {
  const MeshReport r = validate(cube().points, cube().soup, ValidateOptions{false});
  EXPECT_FALSE(r.selfIntersectionsChecked);
  EXPECT_EQ(0u, r.selfIntersections);
  EXPECT_TRUE(r.closed);
}

TEST(Validate, VolumeIsExactFarFromTheOrigin) {
  // CT coordinates are hundreds of mm from the origin; the volume must not lose digits there.
  const MeshReport r = report(tetrahedron(Vec3(-250.25, 180.5, 1200.75)));
  EXPECT_DOUBLE_EQ(36.0, r.volumeMm3);
}

TEST(Validate, IdsOutOfRangeAreOffContours) {
  const Surface s = tetrahedron();
  const PointCloud cloud = test::cloudOf(s.points);
  TriangleSoup soup = s.soup;
  soup.triangles[3] = {1, 2, 7};
  EXPECT_EQ(1u, countVerticesOffContours(cloud, soup.triangles));
  const MeshReport r = validate(cloud, soup);
  EXPECT_EQ(1u, r.verticesOffContours);
  EXPECT_EQ(0u, validate(cloud, s.soup).verticesOffContours);
}

}  // namespace
}  // namespace fm
