#include "core/mesh/Predicates.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fm {
namespace {

// Kettner et al., "Classroom examples of robustness problems in geometric computations": near
// the line y = x, naive double evaluation of this orientation gives wrong and inconsistent
// signs. The exact sign of orient(a, (12, 12), (24, 24)) is sign(a.y - a.x).
TEST(Predicates, Orient2dIsExactNearADegenerateLine) {
  int checked = 0;
  for (int i = 0; i < 64; ++i) {
    for (int j = 0; j < 64; ++j) {
      const double ax = 0.5 + i * std::ldexp(1.0, -53);
      const double ay = 0.5 + j * std::ldexp(1.0, -53);
      const int expected = (ay > ax) - (ay < ax);
      ASSERT_EQ(expected, orient2d(Vec2(ax, ay), Vec2(12, 12), Vec2(24, 24)));
      ++checked;
    }
  }
  EXPECT_EQ(4096, checked);
}

TEST(Predicates, Orient3dIsExactNearADegeneratePlane) {
  for (int i = 0; i < 32; ++i) {
    for (int j = 0; j < 32; ++j) {
      const double ax = 0.5 + i * std::ldexp(1.0, -53);
      const double ay = 0.5 + j * std::ldexp(1.0, -53);
      const int expected = (ay > ax) - (ay < ax);
      // ((b - a) x (c - a)) has z-component 12 (ay - ax); d - a points up.
      ASSERT_EQ(expected,
                orient3d(Vec3(ax, ay, 0), Vec3(12, 12, 0), Vec3(24, 24, 0), Vec3(ax, ay, 1)));
    }
  }
}

TEST(Predicates, SignConventions) {
  const Vec3 o(0, 0, 0), x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  EXPECT_EQ(1, orient3d(o, x, y, z));
  EXPECT_EQ(-1, orient3d(o, y, x, z));
  EXPECT_EQ(0, orient3d(o, x, y, Vec3(5, -7, 0)));
  EXPECT_EQ(1, orient2d(Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)));
  EXPECT_EQ(1, orient2dProjected(o, x, y, 2));
  EXPECT_EQ(1, orient2dProjected(o, y, z, 0));
  EXPECT_EQ(1, orient2dProjected(o, z, x, 1));
}

TEST(Predicates, CollinearOnACtGrid) {
  // a, 2a and 4a are exactly collinear (doubling is exact) although 0.1, 0.2 and 0.3 are not
  // representable and 4a - a rounds.
  const Vec3 a(0.1, 0.2, 0.3);
  EXPECT_TRUE(collinear(a, 2 * a, 4 * a));
  Vec3 off = 4 * a;
  off.z() = std::nextafter(off.z(), 2.0);
  EXPECT_FALSE(collinear(a, 2 * a, off));
}

}  // namespace
}  // namespace fm
