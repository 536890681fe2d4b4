#include "core/patches/Patch.h"

#include "core/geometry/Error.h"
#include "tests/patches/PatchInvariants.h"
#include "tests/patches/SyntheticCloud.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace fm::test {
namespace {

TEST(Patch, SlicesWithoutANeighbourSliceAreListedAsSingleSlice) {
  const PointCloud cloud = makeCloud({{0, circle({0, 0}, 10, 8)}, {2, circle({0, 0}, 10, 8)}});
  std::vector<PointId> cluster(cloud.size());
  for (PointId p = 0; p < cloud.size(); ++p) cluster[p] = p;
  PatchStats stats;
  const Patch patch = buildPatch(cloud, cluster, {}, &stats);
  EXPECT_TRUE(patch.triangles.empty());
  ASSERT_EQ(patch.unsewn.size(), 16u);
  for (const UnsewnPoint& u : patch.unsewn) EXPECT_EQ(u.reason, UnsewnReason::SingleSlice);
  EXPECT_EQ(stats.singleSlicePoints, 16u);
  EXPECT_EQ(stats.slicePairs, 0u);
  EXPECT_EQ(stats.uncoveredPoints, 16u);
  EXPECT_TRUE(isSoundPatch(cloud, patch, cluster));
}

TEST(Patch, ResultDoesNotDependOnClusterOrderOrDuplicates) {
  const PointCloud cloud = makeCloud({{0, circle({0, 0}, 10, 24)}, {1, circle({0, 0}, 10, 30)}});
  const auto cluster = join({run(cloud, 0, 20, 10), run(cloud, 1, 25, 12)});
  auto shuffled = join({cluster, run(cloud, 0, 22, 3)});
  std::reverse(shuffled.begin(), shuffled.end());
  const Patch a = buildPatch(cloud, cluster);
  const Patch b = buildPatch(cloud, shuffled);
  EXPECT_FALSE(a.triangles.empty());
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.unsewn.size(), b.unsewn.size());
}

TEST(Patch, EmptyClusterGivesAnEmptyPatch) {
  const PointCloud cloud = makeCloud({{0, circle({0, 0}, 10, 8)}});
  const Patch patch = buildPatch(cloud, std::vector<PointId>{});
  EXPECT_TRUE(patch.triangles.empty());
  EXPECT_TRUE(patch.unsewn.empty());
}

TEST(Patch, OptionsOutOfRangeAreInputErrors) {
  const PointCloud cloud = makeCloud({{0, circle({0, 0}, 10, 8)}});
  const std::vector<PointId> cluster{0, 1};
  PatchOptions bad;
  bad.finishFactor = 0.0;
  EXPECT_THROW(buildPatch(cloud, cluster, bad), InputError);
  bad = {};
  bad.maxPairMeanDistanceMm = -1.0;
  EXPECT_THROW(buildPatch(cloud, cluster, bad), InputError);
  bad = {};
  bad.isolatedRunMaxPoints = -1;
  EXPECT_THROW(buildPatch(cloud, cluster, bad), InputError);
}

TEST(Patch, StatsAddUp) {
  PatchStats a, b;
  a.triangles = 3;
  a.nToM = 1;
  a.minAngles.add(25.0);
  b.triangles = 4;
  b.minAngles.add(5.0);
  a.add(b);
  EXPECT_EQ(a.triangles, 7u);
  EXPECT_EQ(a.nToM, 1u);
  EXPECT_EQ(a.minAngles.bins[0], 1u);
  EXPECT_EQ(a.minAngles.bins[2], 1u);
  EXPECT_EQ(a.minAngles.minDeg, 5.0);
}

TEST(Patch, ReasonsHaveReadableNames) {
  EXPECT_STREQ(toString(UnsewnReason::BranchEnd), "branch end");
  EXPECT_STREQ(toString(UnsewnReason::IsolatedRun), "isolated run");
}

}  // namespace
}  // namespace fm::test
