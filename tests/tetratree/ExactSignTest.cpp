#include "core/tetratree/ExactSign.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fm {
namespace {

TEST(ExactSign, SeesWhatRoundingLoses) {
  // Rounded: (1e16 + 1) - 1e16 = 0; exact: 1.
  EXPECT_EQ(exactDotSign(Vec3(1e16, 1, -1e16), Vec3(1, 1, 1)), 1);
  EXPECT_EQ(exactDotSign(Vec3(1e16, -1, -1e16), Vec3(1, 1, 1)), -1);
  // 1 + 2^-60 - 1 rounds to 0.
  EXPECT_EQ(exactDotSign(Vec3(1.0, std::ldexp(1.0, -60), -1.0), Vec3(1, 1, 1)), 1);
}

TEST(ExactSign, ExactZeroAndPlainCases) {
  EXPECT_EQ(exactDotSign(Vec3::Zero(), Vec3(1, 2, 3)), 0);
  EXPECT_EQ(exactDotSign(Vec3(3, 5, 7), Vec3(5, -3, 0)), 0);
  EXPECT_EQ(exactDotSign(Vec3(1, 2, 3), Vec3(1, 1, 1)), 1);
  EXPECT_EQ(exactDotSign(Vec3(-1, -2, -3), Vec3(1, 1, 1)), -1);
  // 0.1 * 3 and 0.2 * 1.5 are the same real number (both are 3 * 0.1's double), so exactly 0.
  EXPECT_EQ(exactDotSign(Vec3(0.1, 0.2, 0.0), Vec3(3.0, -1.5, 0.0)), 0);
}

}  // namespace
}  // namespace fm
