#include "core/phantom/Random.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fm {
namespace {

TEST(Random, EngineWordsArePortable) {
  // The standard fixes mt19937_64's 10000th output for the default seed; our conversions build
  // on the raw words only, so this pins the whole chain to the standard.
  std::mt19937_64 engine;
  engine.discard(9999);
  EXPECT_EQ(engine(), 9981545732273789042ull);
}

TEST(Random, UniformIsInUnitIntervalWithMeanHalf) {
  std::mt19937_64 engine(7);
  double sum = 0.0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double u = uniform01(engine);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.005);
}

TEST(Random, GaussianHasUnitVarianceAndIsReproducible) {
  GaussianSource a(42), b(42), c(43);
  double sum = 0.0, sum2 = 0.0;
  int differ = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = a.next();
    ASSERT_EQ(x, b.next());
    if (x != c.next()) ++differ;
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.0, 0.01);
  EXPECT_NEAR(std::sqrt(sum2 / n - mean * mean), 1.0, 0.01);
  EXPECT_EQ(differ, n);
}

TEST(Random, SeedMixingSeparatesStreams) {
  EXPECT_NE(mixSeed(1, 0), mixSeed(1, 1));
  EXPECT_NE(mixSeed(1, 0), mixSeed(2, 0));
  EXPECT_EQ(mixSeed(5, 9), mixSeed(5, 9));
}

}  // namespace
}  // namespace fm
