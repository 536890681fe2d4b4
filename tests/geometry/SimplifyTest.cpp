#include "core/geometry/Simplify.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace fm {
namespace {

/// A square of side 10 sampled every 0.5 (80 points), with a 0.3 bump on one side.
Contour sampledSquare() {
  Contour c;
  c.slice = 3;
  auto add = [&](double x, double y) {
    c.points.emplace_back(x, y, 7.0);
    c.grid.emplace_back(x, y);
  };
  for (int i = 0; i < 20; ++i) add(i * 0.5, (i == 10) ? -0.3 : 0.0);
  for (int i = 0; i < 20; ++i) add(10, i * 0.5);
  for (int i = 0; i < 20; ++i) add(10 - i * 0.5, 10);
  for (int i = 0; i < 20; ++i) add(0, 10 - i * 0.5);
  return c;
}

TEST(Simplify, ZeroToleranceKeepsEveryPoint) {
  const Contour c = sampledSquare();
  EXPECT_EQ(simplifyContour(c, 0.0).points.size(), c.points.size());
}

TEST(Simplify, KeepsOnlyOriginalPointsAndCorners) {
  const Contour c = sampledSquare();
  const Contour s = simplifyContour(c, 0.1);
  std::set<std::tuple<double, double, double>> original;
  for (const Vec3& p : c.points) original.emplace(p.x(), p.y(), p.z());
  for (const Vec3& p : s.points)
    EXPECT_TRUE(original.count({p.x(), p.y(), p.z()})) << p.transpose();
  // Four corners, the bump and its two neighbours survive a 0.1 mm tolerance.
  EXPECT_EQ(s.points.size(), 7u);
  EXPECT_EQ(s.slice, 3);
  EXPECT_EQ(s.grid.size(), s.points.size());
  // A tolerance above the bump drops it.
  EXPECT_EQ(simplifyContour(c, 0.5).points.size(), 4u);
}

}  // namespace
}  // namespace fm
