#include "core/mesh/SelfIntersection.h"

#include "core/mesh/TriangleIntersection.h"
#include "core/mesh/Validate.h"
#include "tests/mesh/MeshFixtures.h"

#include <gtest/gtest.h>

namespace fm {
namespace {

using test::soupOf;
using test::Surface;
using test::tetrahedron;

// Appends @p b to @p a; when @p shared maps an index of b to an index of a, that vertex is
// shared (same index), otherwise b's vertices are new.
Surface join(Surface a, const Surface& b, const std::vector<std::pair<PointId, PointId>>& shared) {
  std::vector<PointId> map(b.points.size());
  for (PointId i = 0; i < b.points.size(); ++i) {
    map[i] = static_cast<PointId>(a.points.size());
    for (auto [from, to] : shared) {
      if (from == i) map[i] = to;
    }
    if (map[i] == a.points.size()) a.points.push_back(b.points[i]);
  }
  for (Triangle t : b.soup.triangles) {
    for (PointId& v : t) v = map[v];
    a.soup.add(t);
  }
  return a;
}

TEST(SelfIntersection, InterpenetratingTetrahedra) {
  // The second tetrahedron's corner (1, 1, 1) is inside the first: its faces x = 1, y = 1 and
  // z = 1 cut the first's slanted face; nothing else meets (the slanted faces are parallel).
  const Surface s = join(tetrahedron(), tetrahedron(Vec3(1, 1, 1)), {});
  const auto pairs = selfIntersectingPairs(s.points, s.soup.triangles);
  const std::vector<std::pair<std::size_t, std::size_t>> expected = {{3, 4}, {3, 5}, {3, 6}};
  EXPECT_EQ(expected, pairs);
  EXPECT_EQ(3u, validate(s.points, s.soup).selfIntersections);
}

TEST(SelfIntersection, TetrahedraSharingOnlyAVertexDoNotIntersect) {
  // The second tetrahedron stands on the apex (0, 0, 6) of the first.
  const Surface s = join(tetrahedron(), tetrahedron(Vec3(0, 0, 6)), {{0, 3}});
  ASSERT_EQ(7u, s.points.size());
  EXPECT_EQ(0u, countSelfIntersections(s.points, s.soup.triangles));
}

TEST(SelfIntersection, TetrahedraSharingOnlyAnEdgeDoNotIntersect) {
  // The second lies in y <= 0, z <= 0 and the first in y >= 0, z >= 0: they share the edge from
  // (0, 0, 0) to (6, 0, 0) and nothing else.
  Surface s = tetrahedron();
  s.points.push_back(Vec3(3, -6, -1));
  s.points.push_back(Vec3(3, -1, -6));
  s.soup.add({0, 4, 1});
  s.soup.add({0, 5, 4});
  s.soup.add({1, 4, 5});
  s.soup.add({0, 1, 5});
  EXPECT_EQ(0u, countSelfIntersections(s.points, s.soup.triangles));
}

TEST(SelfIntersection, AdjacentCubeFacesDoNotIntersect) {
  const Surface c = test::cube();
  EXPECT_EQ(0u, countSelfIntersections(c.points, c.soup.triangles));
}

TEST(SelfIntersection, CoplanarFoldOverSharedEdgeIntersects) {
  const std::vector<Vec3> p = {Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(2, 3, 0), Vec3(1, 1, 0)};
  EXPECT_TRUE(trianglesIntersect(p, {0, 1, 2}, {1, 0, 3}));  // 3 on the same side as 2
  const std::vector<Vec3> q = {Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(2, 3, 0), Vec3(1, -1, 0)};
  EXPECT_FALSE(trianglesIntersect(q, {0, 1, 2}, {1, 0, 3}));  // a flat, unfolded pair
}

TEST(SelfIntersection, CoplanarOverlapAtASharedVertex) {
  const std::vector<Vec3> p = {Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(0, 4, 0),
                               Vec3(4, 1, 0), Vec3(4, 5, 0), Vec3(8, 2, 0)};
  EXPECT_TRUE(trianglesIntersect(p, {0, 1, 2}, {0, 3, 4}));   // sectors overlap near 0
  EXPECT_FALSE(trianglesIntersect(p, {0, 1, 3}, {0, 4, 2}));  // sectors on either side
  // Sectors touching along the ray through 3, which is not a shared edge: the triangles share
  // the segment from 0 to 3.
  EXPECT_TRUE(trianglesIntersect(p, {0, 1, 3}, {0, 5, 4}));
}

TEST(SelfIntersection, NonCoplanarPairsAtASharedVertex) {
  const std::vector<Vec3> p = {Vec3(0, 0, 0), Vec3(4, -2, 0), Vec3(4, 2, 0),  Vec3(2, 0, -3),
                               Vec3(2, 0, 3), Vec3(-4, 0, 3), Vec3(-4, 1, -3)};
  EXPECT_TRUE(trianglesIntersect(p, {0, 1, 2}, {0, 3, 4}));   // a fin through the triangle
  EXPECT_FALSE(trianglesIntersect(p, {0, 1, 2}, {0, 5, 6}));  // a fin on the other side
}

TEST(SelfIntersection, TouchingWithoutSharingCounts) {
  // Two triangles meeting at one point that is a vertex of only one of them by index.
  const std::vector<Vec3> p = {Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(0, 4, 0),
                               Vec3(1, 1, 0), Vec3(1, 1, 5), Vec3(2, 1, 5)};
  EXPECT_TRUE(trianglesIntersect(p, {0, 1, 2}, {3, 4, 5}));
  const std::vector<Vec3> q = {Vec3(0, 0, 0),      Vec3(4, 0, 0), Vec3(0, 4, 0),
                               Vec3(1, 1, 1e-300), Vec3(1, 1, 5), Vec3(2, 1, 5)};
  EXPECT_FALSE(trianglesIntersect(q, {0, 1, 2}, {3, 4, 5}));
}

TEST(SelfIntersection, SphereHasNone) {
  const Surface s = test::uvSphere(10, 24, 48);
  EXPECT_EQ(0u, countSelfIntersections(s.points, s.soup.triangles));
}

TEST(SelfIntersection, DentedSphereIntersectsItself) {
  // Pushing the north pole through the south pole makes its fan cross the far side.
  Surface s = test::uvSphere(10, 12, 16);
  s.points[0] = Vec3(0, 0, -12);
  EXPECT_GT(countSelfIntersections(s.points, s.soup.triangles), 0u);
}

}  // namespace
}  // namespace fm
