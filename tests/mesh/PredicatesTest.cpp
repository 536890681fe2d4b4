#include "core/mesh/Predicates.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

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

// Points of two slices of a CT grid (two planes normal to one axis) in nearly degenerate
// positions: collinear or parallel up to a few ulps, or exactly, with non-representable
// spacings. The shortcut for such configurations must give the full expansion's sign in every
// order of the four points.
TEST(Predicates, Orient3dOnTwoSlicesMatchesTheFullExpansion) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uniform_int_distribution<int> ulps(-3, 3), pick(0, 3);
  auto jitter = [&](double v) {
    for (int n = ulps(rng); n != 0; n += n > 0 ? -1 : 1) v = std::nextafter(v, n > 0 ? 1e9 : -1e9);
    return v;
  };
  int results[3] = {0, 0, 0};
  for (int trial = 0; trial < 4000; ++trial) {
    const int axis = trial % 3, u = (axis + 1) % 3, v = (axis + 2) % 3;
    const double z0 = 0.8633 * (trial % 17), z1 = z0 + (trial % 2 ? 0.8633 : -1.25);
    const Vec3 origin(unit(rng), unit(rng), unit(rng)), dir(unit(rng), unit(rng), unit(rng));
    std::array<Vec3, 4> p;
    // Which points lie on the second plane: none, one, two or three of them.
    const int onSecond = pick(rng);
    for (int i = 0; i < 4; ++i) {
      Vec3 q = origin + (0.1 + 0.37 * i) * dir;  // on one line
      if (i == 3 && trial % 4 == 0) q = origin + 0.7 * Vec3(unit(rng), unit(rng), unit(rng));
      q[u] = jitter(q[u]);
      q[v] = jitter(q[v]);
      q[axis] = i < onSecond ? z1 : z0;
      p[i] = q;
    }
    std::array<int, 4> order = {0, 1, 2, 3};
    do {
      const Vec3 &a = p[order[0]], &b = p[order[1]], &c = p[order[2]], &d = p[order[3]];
      const int expected = detail::orient3dFullExpansion(a, b, c, d);
      ASSERT_EQ(expected, orient3d(a, b, c, d)) << "trial " << trial;
      ++results[expected + 1];
    } while (std::next_permutation(order.begin(), order.end()));
  }
  // Both signs and exact zeros were met.
  EXPECT_GT(results[0], 1000);
  EXPECT_GT(results[1], 1000);
  EXPECT_GT(results[2], 1000);
}

}  // namespace
}  // namespace fm
