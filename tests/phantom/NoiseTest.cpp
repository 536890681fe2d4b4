#include "core/phantom/Noise.h"

#include <gtest/gtest.h>

namespace fm {
namespace {

TEST(ValueNoise, RangeDeterminismAndSeed) {
  const ValueNoise a(3, 2.5, 2), b(3, 2.5, 2), c(4, 2.5, 2);
  double lo = 1.0, hi = 0.0;
  int differ = 0;
  for (int i = 0; i < 4000; ++i) {
    const Vec3 p(0.37 * i, -0.11 * i, 0.05 * i - 50.0);
    const double v = a(p);
    ASSERT_EQ(v, b(p));
    if (v != c(p)) ++differ;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  EXPECT_GE(lo, 0.0);
  EXPECT_LE(hi, 1.0);
  EXPECT_LT(lo, 0.3);  // it does vary over its range
  EXPECT_GT(hi, 0.7);
  EXPECT_GT(differ, 3900);
}

TEST(ValueNoise, IsSmoothAtItsCellScale) {
  // The documented gradient bound (1.9 * octaves / cell) is what the fracture gap relies on.
  const ValueNoise noise(11, 6.0, 2);
  const double step = 0.01, bound = 1.9 * 2 / 6.0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 p(0.731 * i, 0.413 * i, -0.297 * i);
    for (int a = 0; a < 3; ++a) {
      const Vec3 q = p + step * Vec3::Unit(a);
      EXPECT_LE(std::abs(noise(q) - noise(p)) / step, bound) << i;
    }
  }
}

}  // namespace
}  // namespace fm
