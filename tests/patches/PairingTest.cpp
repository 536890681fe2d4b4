#include "core/patches/Pairing.h"

#include "core/patches/Patch.h"
#include "tests/patches/PatchInvariants.h"
#include "tests/patches/SyntheticCloud.h"

#include <gtest/gtest.h>

namespace fm::test {
namespace {

PointCloud twoCircles() {
  return makeCloud({{0, circle({0, 0}, 10, 24)}, {1, circle({0, 0}, 10, 24)}});
}

std::vector<PointId> allIds(const PointCloud& cloud) {
  std::vector<PointId> ids(cloud.size());
  for (PointId p = 0; p < cloud.size(); ++p) ids[p] = p;
  return ids;
}

TEST(TwoToTwo, ClosestPairsAreSewnOneToOne) {
  const PointCloud cloud = twoCircles();
  const auto cluster =
      join({run(cloud, 0, 0, 7), run(cloud, 0, 12, 7), run(cloud, 1, 12, 7), run(cloud, 1, 0, 7)});
  PatchStats stats;
  const Patch patch = buildPatch(cloud, cluster, {}, &stats);
  EXPECT_EQ(patch.triangles.size(), 24u);  // 2 x ((7 - 1) + (7 - 1))
  EXPECT_TRUE(patch.unsewn.empty());
  EXPECT_TRUE(isSoundPatch(cloud, patch, cluster));
  EXPECT_EQ(outwardFraction(cloud, patch, {0, 0}), 1.0);
  EXPECT_EQ(stats.twoToTwo, 1u);
  EXPECT_EQ(stats.oneToOneStrips, 2u);
}

TEST(TwoToTwo, PairAboveTheThresholdIsLeftAsTwoBranchEnds) {
  // Slice 0: circles at (0,0) and (40,0); slice 1: circles at (0,0) and (0,40).
  const PointCloud cloud = makeCloud({{0, circle({0, 0}, 5, 16)},
                                      {0, circle({40, 0}, 5, 16)},
                                      {1, circle({0, 0}, 5, 16)},
                                      {1, circle({0, 40}, 5, 16)}});
  const auto cluster = allIds(cloud);
  PatchStats stats;
  const Patch patch = buildPatch(cloud, cluster, {}, &stats);
  EXPECT_EQ(patch.triangles.size(), 32u);
  EXPECT_TRUE(isSoundPatch(cloud, patch, cluster));
  ASSERT_EQ(patch.unsewn.size(), 32u);
  for (const UnsewnPoint& u : patch.unsewn) {
    EXPECT_EQ(u.reason, UnsewnReason::BranchEnd);
    EXPECT_TRUE(cloud[u.id].contour == 1 || cloud[u.id].contour == 3);
  }
  ASSERT_EQ(patch.branchEnds.size(), 2u);
  EXPECT_EQ(patch.branchEnds[0].slice, 0);
  EXPECT_EQ(patch.branchEnds[0].towardSlice, 1);
  EXPECT_TRUE(patch.branchEnds[0].closed);
  EXPECT_EQ(patch.branchEnds[0].points, whole(cloud, 1));
  EXPECT_EQ(patch.branchEnds[1].towardSlice, 0);
  EXPECT_EQ(stats.twoToTwo, 1u);
  EXPECT_EQ(stats.branchEnds, 2u);
  EXPECT_EQ(stats.branchEndPoints, 32u);
}

TEST(NToM, ThreeToThreeIsThreeOneToOneStrips) {
  const PointCloud cloud = twoCircles();
  const auto cluster = join({run(cloud, 0, 0, 5), run(cloud, 0, 8, 5), run(cloud, 0, 16, 5),
                             run(cloud, 1, 0, 5), run(cloud, 1, 8, 5), run(cloud, 1, 16, 5)});
  PatchStats stats;
  const Patch patch = buildPatch(cloud, cluster, {}, &stats);
  EXPECT_EQ(patch.triangles.size(), 24u);  // 3 x ((5 - 1) + (5 - 1))
  EXPECT_TRUE(patch.unsewn.empty());
  EXPECT_TRUE(isSoundPatch(cloud, patch, cluster));
  EXPECT_EQ(stats.nToM, 1u);
  EXPECT_EQ(stats.oneToOneStrips, 3u);
}

TEST(NToM, ThreeToTwoLeavesTheUnmatchedPolylineAsABranchEnd) {
  const PointCloud cloud = twoCircles();
  const auto lonely = run(cloud, 0, 16, 5);
  const auto cluster = join(
      {run(cloud, 0, 0, 5), run(cloud, 0, 8, 5), lonely, run(cloud, 1, 0, 5), run(cloud, 1, 8, 5)});
  PatchStats stats;
  const Patch patch = buildPatch(cloud, cluster, {}, &stats);
  EXPECT_EQ(patch.triangles.size(), 16u);
  EXPECT_TRUE(isSoundPatch(cloud, patch, cluster));
  ASSERT_EQ(patch.unsewn.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(patch.unsewn[k].id, lonely[k]);
    EXPECT_EQ(patch.unsewn[k].reason, UnsewnReason::BranchEnd);
  }
  ASSERT_EQ(patch.branchEnds.size(), 1u);
  EXPECT_EQ(patch.branchEnds[0].points, lonely);
  EXPECT_EQ(stats.nToM, 1u);
}

TEST(NToM, TwoToThreeReducesToAOneToTwoStarAndAPair) {
  const PointCloud cloud = twoCircles();
  const auto cluster = join({run(cloud, 0, 0, 11), run(cloud, 0, 14, 7), run(cloud, 1, 0, 5),
                             run(cloud, 1, 6, 5), run(cloud, 1, 14, 7)});
  PatchStats stats;
  const Patch patch = buildPatch(cloud, cluster, {}, &stats);
  EXPECT_TRUE(isSoundPatch(cloud, patch, cluster));
  EXPECT_EQ(outwardFraction(cloud, patch, {0, 0}), 1.0);
  EXPECT_EQ(stats.nToM, 1u);
  EXPECT_EQ(stats.oneToManyStars, 1u);
  EXPECT_EQ(stats.oneToOneStrips, 1u);
  EXPECT_TRUE(patch.branchEnds.empty());
  for (const UnsewnPoint& u : patch.unsewn) EXPECT_EQ(u.reason, UnsewnReason::BeyondFinish);
  EXPECT_LE(patch.unsewn.size(), 1u);  // at most the crotch point under the 1-point gap
  EXPECT_EQ(stats.nonManifoldVertices, 0u);
}

TEST(BranchEnd, ContourThatEndsBetweenSlicesIsABoundaryLoopNotAHole) {
  // Two tubes on slices 0 and 1; only the first goes on to slice 2.
  const PointCloud cloud = makeCloud({{0, circle({0, 0}, 10, 24)},
                                      {0, circle({30, 0}, 10, 24)},
                                      {1, circle({0, 0}, 10, 24)},
                                      {1, circle({30, 0}, 10, 24)},
                                      {2, circle({0, 0}, 10, 24)}});
  const auto cluster = allIds(cloud);
  PatchStats stats;
  const Patch patch = buildPatch(cloud, cluster, {}, &stats);
  EXPECT_EQ(patch.triangles.size(), 3u * 48u);
  EXPECT_TRUE(patch.unsewn.empty());
  EXPECT_TRUE(isSoundPatch(cloud, patch, cluster));
  ASSERT_EQ(patch.branchEnds.size(), 1u);
  EXPECT_EQ(patch.branchEnds[0].slice, 1);
  EXPECT_EQ(patch.branchEnds[0].towardSlice, 2);
  EXPECT_EQ(patch.branchEnds[0].points, whole(cloud, 3));
  EXPECT_EQ(stats.twoToTwo, 1u);
  EXPECT_EQ(stats.oneToTwo, 1u);
}

TEST(Pairing, LoneFacingPolylinesArePairedWhateverTheirDistance) {
  const PointCloud cloud = makeCloud({{0, circle({0, 0}, 5, 8)}, {1, circle({50, 0}, 5, 8)}});
  const std::vector<Polyline> lower{{whole(cloud, 0), true, 0, 0}};
  const std::vector<Polyline> upper{{whole(cloud, 1), true, 1, 1}};
  const Pairing pairing = pairPolylines(cloud, lower, upper, {});
  ASSERT_EQ(pairing.stars.size(), 1u);
  EXPECT_TRUE(pairing.unpairedLower.empty());
}

}  // namespace
}  // namespace fm::test
