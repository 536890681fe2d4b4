#include "core/patches/TriangleSetCheck.h"

#include "tests/patches/SyntheticCloud.h"

#include <gtest/gtest.h>

namespace fm::test {
namespace {

// Points 0..3 on slice 0, 4..7 on slice 1 (unit squares).
PointCloud squares() {
  const std::vector<Vec2> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  return makeCloud({{0, square}, {1, square}});
}

TEST(TriangleSetCheck, CountsBoundaryNonManifoldMisorientedDuplicateAndUncovered) {
  const PointCloud cloud = squares();
  const std::vector<PointId> points{0, 1, 2, 3, 4, 5, 6, 7};
  std::vector<Triangle> triangles{{0, 1, 4}, {5, 4, 1}};
  TriangleSetReport r = checkTriangles(cloud, triangles, points);
  EXPECT_EQ(r.nonManifoldEdges, 0u);
  EXPECT_EQ(r.misorientedEdges, 0u);
  EXPECT_EQ(r.boundaryEdges, 4u);
  EXPECT_EQ(r.uncoveredPoints, 4u);

  triangles.push_back({1, 4, 6});  // third triangle on edge 1-4, same direction as the first
  r = checkTriangles(cloud, triangles, points);
  EXPECT_EQ(r.nonManifoldEdges, 1u);
  EXPECT_EQ(r.misorientedEdges, 1u);  // 1->4 in the first and the third
  triangles.pop_back();

  triangles.push_back({4, 1, 0});  // the first one reversed
  r = checkTriangles(cloud, triangles, points);
  EXPECT_EQ(r.duplicateTriangles, 1u);
  EXPECT_EQ(r.nonManifoldEdges, 1u);
}

TEST(TriangleSetCheck, TwoFansMeetingAtOneVertexAreOneBowtie) {
  const PointCloud cloud = squares();
  std::vector<Triangle> triangles{{0, 1, 4}, {2, 3, 4}};  // they share vertex 4 only
  EXPECT_EQ(checkTriangles(cloud, triangles, std::vector<PointId>{}).nonManifoldVertices, 1u);
  triangles.push_back({1, 2, 4});  // the gap between them filled: one fan round 4
  EXPECT_EQ(checkTriangles(cloud, triangles, std::vector<PointId>{}).nonManifoldVertices, 0u);
}

TEST(TriangleSetCheck, DegenerateTrianglesAreCountedAndMinAnglesBinned) {
  const PointCloud cloud = squares();
  const std::vector<Triangle> triangles{{0, 0, 1}, {0, 1, 5}};
  const TriangleSetReport r = checkTriangles(cloud, triangles, std::vector<PointId>{});
  EXPECT_EQ(r.degenerateTriangles, 1u);
  EXPECT_EQ(r.boundaryEdges, 2u);      // 1-5 and 5-0: the side 0-0 is no edge
  EXPECT_EQ(r.nonManifoldEdges, 1u);   // 0-1: twice in the degenerate one, once in the other
  EXPECT_EQ(r.minAngles.bins[4], 1u);  // right isoceles: 45 degrees
  EXPECT_NEAR(r.minAngles.minDeg, 45.0, 1e-9);
  EXPECT_NEAR(minAngleDeg(cloud, triangles[1]), 45.0, 1e-9);
}

}  // namespace
}  // namespace fm::test
