// Exact counts of the sewing primitives on tiny hand-made inputs.
#include "core/mesh/Validate.h"
#include "core/sewing/ChainStrip.h"
#include "core/sewing/EarClipping.h"
#include "core/sewing/MinAreaTriangulation.h"
#include "tests/sewing/ContourStacks.h"

#include <Eigen/Geometry>

#include <gtest/gtest.h>

namespace fm {
namespace {

PointCloud oneLoop(std::vector<Vec2> mm, int slice = 0) {
  return test::makeStackCloud({{slice, std::move(mm)}}, {1, 1, 1});
}

std::vector<PointId> ids(std::size_t n) {
  std::vector<PointId> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<PointId>(i);
  return v;
}

double signedAreaZ(const PointCloud& cloud, const std::vector<Triangle>& tris) {
  double s = 0;
  for (const Triangle& t : tris)
    s += (cloud[t[1]].position - cloud[t[0]].position)
             .cross(cloud[t[2]].position - cloud[t[0]].position)
             .z();
  return s / 2;
}

TEST(EarClip, SquareWithCollinearPointsKeepsOrientationAndArea) {
  // 4 x 4 square with a point in the middle of every side: 8 vertices, 6 triangles, none flat.
  const PointCloud cloud =
      oneLoop({{0, 0}, {2, 0}, {4, 0}, {4, 2}, {4, 4}, {2, 4}, {0, 4}, {0, 2}});
  const auto tris = earClip(cloud, ids(8));
  ASSERT_TRUE(tris);
  EXPECT_EQ(6u, tris->size());
  EXPECT_EQ(0u, countDegenerateTriangles(positionsOf(cloud), *tris));
  EXPECT_DOUBLE_EQ(16.0, signedAreaZ(cloud, *tris));
  std::vector<PointId> cw = ids(8);
  std::reverse(cw.begin(), cw.end());
  const auto down = earClip(cloud, cw);
  ASSERT_TRUE(down);
  EXPECT_DOUBLE_EQ(-16.0, signedAreaZ(cloud, *down));
}

TEST(EarClip, ConcaveCShapeIsTiledWithoutOverlap) {
  const PointCloud cloud =
      oneLoop({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 2}, {3, 2}, {3, 3}, {0, 3}});  // a "C", area 7
  const auto tris = earClip(cloud, ids(8));
  ASSERT_TRUE(tris);
  EXPECT_EQ(6u, tris->size());
  EXPECT_DOUBLE_EQ(7.0, signedAreaZ(cloud, *tris));
  for (const Triangle& t : *tris) {
    EXPECT_GT((cloud[t[1]].position - cloud[t[0]].position)
                  .cross(cloud[t[2]].position - cloud[t[0]].position)
                  .z(),
              0.0);
  }
}

TEST(EarClip, RefusesZeroArea) {
  const PointCloud cloud = oneLoop({{0, 0}, {1, 0}, {2, 0}});
  EXPECT_FALSE(earClip(cloud, ids(3)));
}

TEST(MinArea, QuadPicksTheShorterDiagonalOfAFoldedQuad) {
  // A quad folded along the diagonal 0-2 has less area than split along 1-3.
  const std::vector<Vec3> pts{{0, 0, 0}, {1, 0, 1}, {2, 0, 0}, {1, 1, 0}};
  FragmentContours fragment;
  Contour c;
  for (const Vec3& p : pts) {
    c.points.push_back(p);
    c.grid.push_back(p.head<2>());
  }
  fragment.contours.push_back(c);
  const PointCloud cloud = makePointCloud(fragment);
  const auto tris = minAreaTriangulation(cloud, ids(4), nullptr);
  ASSERT_TRUE(tris);
  ASSERT_EQ(2u, tris->size());
  const auto forbid02 = minAreaTriangulation(
      cloud, ids(4), [](PointId a, PointId b) { return (a == 0 && b == 2) || (a == 2 && b == 0); });
  ASSERT_TRUE(forbid02);
  for (const Triangle& t : *forbid02)
    EXPECT_TRUE(std::find(t.begin(), t.end(), 1) != t.end() &&
                std::find(t.begin(), t.end(), 3) != t.end());
  EXPECT_FALSE(minAreaTriangulation(cloud, ids(4), [](PointId, PointId) { return true; }));
}

TEST(ChainStrip, UsesEveryChainEdgeOnceAndBothEndRungs) {
  // 5 points on slice 0 and 3 on slice 1: 4 + 2 = 6 triangles.
  const PointCloud cloud = test::makeStackCloud(
      {{0, {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}}}, {1, {{0, 0.2}, {2, 0.2}, {4, 0.2}}}},
      {1, 1, 1});
  const std::vector<PointId> lower{0, 1, 2, 3, 4}, upper{5, 6, 7};
  const auto tris = tileChains(cloud, lower, upper, nullptr, 1000);
  ASSERT_TRUE(tris);
  EXPECT_EQ(6u, tris->size());
  // Greedy gives the same count.
  const auto greedy = tileChains(cloud, lower, upper, nullptr, 1);
  ASSERT_TRUE(greedy);
  EXPECT_EQ(6u, greedy->size());
  // Boundary of the strip: 4 + 2 chain edges and the 2 end rungs.
  EXPECT_EQ(8u, countBoundaryEdges(*tris));
}

}  // namespace
}  // namespace fm
