#include "core/geometry/InclusionTest.h"

#include <gtest/gtest.h>

#include <vector>

namespace fm {
namespace {

std::vector<Vec2> square(double x0, double y0, double side) {
  return {{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}};
}

TEST(FeitoTorres, ConvexSquareInsideOutsideBoundary) {
  const auto sq = square(0, 0, 4);
  EXPECT_EQ(feitoTorresInclusion(sq, {2, 2}), Inclusion::Inside);
  EXPECT_EQ(feitoTorresInclusion(sq, {5, 2}), Inclusion::Outside);
  EXPECT_EQ(feitoTorresInclusion(sq, {-0.5, 2}), Inclusion::Outside);
  EXPECT_EQ(feitoTorresInclusion(sq, {4, 2}), Inclusion::OnBoundary);
  EXPECT_EQ(feitoTorresInclusion(sq, {0, 0}), Inclusion::OnBoundary);
}

TEST(FeitoTorres, OrientationDoesNotMatter) {
  auto sq = square(0, 0, 4);
  std::vector<Vec2> reversed(sq.rbegin(), sq.rend());
  EXPECT_EQ(feitoTorresInclusion(reversed, {1, 3}), Inclusion::Inside);
  EXPECT_EQ(feitoTorresInclusion(reversed, {9, 3}), Inclusion::Outside);
}

TEST(FeitoTorres, ConcavePolygonNotch) {
  // A U shape: the notch (2..4, 2..6) is outside.
  const std::vector<Vec2> u = {{0, 0}, {6, 0}, {6, 6}, {4, 6}, {4, 2}, {2, 2}, {2, 6}, {0, 6}};
  EXPECT_EQ(feitoTorresInclusion(u, {3, 4}), Inclusion::Outside);
  EXPECT_EQ(feitoTorresInclusion(u, {1, 4}), Inclusion::Inside);
  EXPECT_EQ(feitoTorresInclusion(u, {5, 5}), Inclusion::Inside);
  EXPECT_EQ(feitoTorresInclusion(u, {3, 1}), Inclusion::Inside);
  // On the covering triangles' shared edges from the origin (below-left of the box) through
  // vertices: the half counts must add up.
  EXPECT_EQ(feitoTorresInclusion(u, {3, 3}), Inclusion::Outside);
  EXPECT_EQ(feitoTorresInclusion(u, {1, 1}), Inclusion::Inside);
}

TEST(FeitoTorres, PointsOnRaysThroughVerticesOfASawtooth) {
  // Vertices on a common line through the covering origin stress the half-count rule.
  const std::vector<Vec2> saw = {{0, 0}, {8, 0}, {8, 8}, {6, 4}, {4, 8}, {2, 4}, {0, 8}};
  EXPECT_EQ(feitoTorresInclusion(saw, {4, 4}), Inclusion::Inside);
  EXPECT_EQ(feitoTorresInclusion(saw, {4, 7}), Inclusion::Inside);
  EXPECT_EQ(feitoTorresInclusion(saw, {3, 7}), Inclusion::Outside);
  EXPECT_EQ(feitoTorresInclusion(saw, {6, 6}), Inclusion::Outside);
  EXPECT_EQ(feitoTorresInclusion(saw, {2, 2}), Inclusion::Inside);
}

TEST(FeitoTorres, DegeneratePolygonsContainNothing) {
  EXPECT_EQ(feitoTorresInclusion(std::vector<Vec2>{}, {0, 0}), Inclusion::Outside);
  EXPECT_EQ(feitoTorresInclusion(std::vector<Vec2>{{0, 0}, {1, 1}}, {0.5, 0.5}),
            Inclusion::Outside);
  const std::vector<Vec2> collinear = {{0, 0}, {1, 0}, {2, 0}, {3, 0}};
  EXPECT_EQ(feitoTorresInclusion(collinear, {1.5, 0.0}), Inclusion::OnBoundary);
  EXPECT_EQ(feitoTorresInclusion(collinear, {1.5, 0.5}), Inclusion::Outside);
  const std::vector<Vec2> duplicates = {{0, 0}, {0, 0}, {4, 0}, {4, 0}, {4, 4}, {0, 4}};
  EXPECT_EQ(feitoTorresInclusion(duplicates, {2, 2}), Inclusion::Inside);
}

TEST(FeitoTorres, SelfTouchingFigureEight) {
  // Two squares touching at (2, 2), traced as one loop.
  const std::vector<Vec2> eight = {{0, 0}, {2, 0}, {2, 2}, {4, 2}, {4, 4}, {2, 4}, {2, 2}, {0, 2}};
  EXPECT_EQ(feitoTorresInclusion(eight, {1, 1}), Inclusion::Inside);
  EXPECT_EQ(feitoTorresInclusion(eight, {3, 3}), Inclusion::Inside);
  EXPECT_EQ(feitoTorresInclusion(eight, {3, 1}), Inclusion::Outside);
  EXPECT_EQ(feitoTorresInclusion(eight, {2, 2}), Inclusion::OnBoundary);
}

TEST(PolygonInside, NestedTouchingAndDisjoint) {
  const auto outer = square(0, 0, 10);
  EXPECT_TRUE(polygonInside(square(2, 2, 3), outer));
  EXPECT_FALSE(polygonInside(outer, square(2, 2, 3)));
  EXPECT_FALSE(polygonInside(square(20, 0, 3), outer));
  // Touching the outer boundary from inside with one vertex: decided by the next vertex.
  EXPECT_TRUE(polygonInside(square(0, 3, 2), outer));
  // The same loop is not nested in itself.
  EXPECT_FALSE(polygonInside(outer, outer));
}

TEST(SignedArea, CounterClockwiseIsPositive) {
  auto sq = square(0, 0, 3);
  EXPECT_DOUBLE_EQ(signedArea(sq), 9.0);
  std::vector<Vec2> reversed(sq.rbegin(), sq.rend());
  EXPECT_DOUBLE_EQ(signedArea(reversed), -9.0);
}

}  // namespace
}  // namespace fm
