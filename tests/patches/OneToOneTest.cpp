#include "core/patches/OneToOne.h"

#include "core/patches/Patch.h"
#include "tests/patches/PatchInvariants.h"
#include "tests/patches/SyntheticCloud.h"

#include <gtest/gtest.h>

namespace fm::test {
namespace {

/// Two circles of radius 10 mm, one slice (1 mm) apart, with n0 and n1 points.
PointCloud twoCircles(int n0, int n1, const GridFrame& frame = {}) {
  return makeCloud({{0, circle({0, 0}, 10, n0)}, {1, circle({0, 0}, 10, n1)}}, frame);
}

std::vector<PointId> unsewnIds(const Patch& patch, UnsewnReason reason) {
  std::vector<PointId> ids;
  for (const UnsewnPoint& u : patch.unsewn) {
    if (u.reason == reason) ids.push_back(u.id);
  }
  return ids;
}

TEST(OneToOne, EqualOpenArcsUseEveryPointInTwoTrianglesPerStep) {
  const PointCloud cloud = twoCircles(24, 24);
  const auto cluster = join({run(cloud, 0, 0, 9), run(cloud, 1, 0, 9)});
  PatchStats stats;
  const Patch patch = buildPatch(cloud, cluster, {}, &stats);
  EXPECT_EQ(patch.triangles.size(), 16u);  // (9 - 1) + (9 - 1)
  EXPECT_TRUE(patch.unsewn.empty());
  EXPECT_TRUE(isSoundPatch(cloud, patch, cluster));
  EXPECT_EQ(outwardFraction(cloud, patch, {0, 0}), 1.0);
  EXPECT_EQ(stats.slicePairs, 1u);
  EXPECT_EQ(stats.oneToOne, 1u);
  EXPECT_EQ(stats.oneToOneStrips, 1u);
  EXPECT_EQ(stats.boundaryEdges, 2u * 8u + 2u);
}

TEST(OneToOne, UnequalOpenArcsOverTheSameAngleAreSewnWhole) {
  const PointCloud cloud = twoCircles(24, 36);
  const auto cluster = join({run(cloud, 0, 0, 9), run(cloud, 1, 0, 13)});  // both 0..120 degrees
  const Patch patch = buildPatch(cloud, cluster);
  EXPECT_EQ(patch.triangles.size(), 20u);  // (9 - 1) + (13 - 1)
  EXPECT_TRUE(patch.unsewn.empty());
  EXPECT_TRUE(isSoundPatch(cloud, patch, cluster));
  EXPECT_EQ(outwardFraction(cloud, patch, {0, 0}), 1.0);
}

TEST(OneToOne, FinishRuleStopsAtTwiceTheMeanDistance) {
  // Lower 0..60 degrees, upper 0..180. The symmetric mean distance is 3.98 mm, the limit 7.96:
  // upper points at 75, 90, 105 degrees (2.80, 5.27, 7.72 mm from the lower end) are fanned,
  // 120 degrees (10.05 mm) and beyond are not.
  const PointCloud cloud = twoCircles(24, 24);
  const auto cluster = join({run(cloud, 0, 0, 5), run(cloud, 1, 0, 13)});
  const Patch patch = buildPatch(cloud, cluster);
  EXPECT_EQ(patch.triangles.size(), 11u);  // 4 lower edges + 7 upper edges
  EXPECT_EQ(unsewnIds(patch, UnsewnReason::BeyondFinish), run(cloud, 1, 8, 5));
  EXPECT_EQ(patch.unsewn.size(), 5u);
  EXPECT_TRUE(isSoundPatch(cloud, patch, cluster));
}

TEST(OneToOne, OverhangAtTheStartIsFannedBackWithinTheLimit) {
  // Lower 60..180 degrees, upper 0..180: the zip starts above the lower start (60 degrees); the
  // limit is 3.68 mm, so only the upper point at 45 degrees (2.80 mm) joins the head fan.
  const PointCloud cloud = twoCircles(24, 24);
  const auto cluster = join({run(cloud, 0, 4, 9), run(cloud, 1, 0, 13)});
  const Patch patch = buildPatch(cloud, cluster);
  EXPECT_EQ(patch.triangles.size(), 17u);  // 1 head + 8 lower edges + 8 upper edges
  EXPECT_EQ(unsewnIds(patch, UnsewnReason::BeyondFinish), run(cloud, 1, 0, 3));
  EXPECT_TRUE(isSoundPatch(cloud, patch, cluster));
  EXPECT_EQ(outwardFraction(cloud, patch, {0, 0}), 1.0);
}

TEST(OneToOne, StackOfCirclesIsAClosedOutwardTube) {
  std::vector<SliceLoop> loops;
  for (int k = 0; k < 5; ++k) loops.push_back({k, circle({3, -2}, 10, 24, 7.0 * k)});
  const PointCloud cloud = makeCloud(loops);
  std::vector<PointId> cluster(cloud.size());
  for (PointId p = 0; p < cloud.size(); ++p) cluster[p] = p;
  PatchStats stats;
  const Patch patch = buildPatch(cloud, cluster, {}, &stats);
  EXPECT_EQ(patch.triangles.size(), 4u * 48u);
  EXPECT_TRUE(patch.unsewn.empty());
  EXPECT_TRUE(patch.branchEnds.empty());
  EXPECT_TRUE(isSoundPatch(cloud, patch, cluster));
  EXPECT_EQ(outwardFraction(cloud, patch, {3, -2}), 1.0);
  EXPECT_EQ(stats.boundaryEdges, 48u);  // the two caps
  EXPECT_EQ(stats.oneToOne, 4u);
  EXPECT_EQ(stats.closedLoopStrips, 4u);
  EXPECT_EQ(stats.nonManifoldEdges, 0u);
  std::size_t binned = 0;
  for (std::size_t b : stats.minAngles.bins) binned += b;
  EXPECT_EQ(binned, patch.triangles.size());
  EXPECT_GT(stats.minAngles.minDeg, 10.0);
}

TEST(OneToOne, MirroredGridFrameFlipsTrianglesSoTheyStillFaceOut) {
  GridFrame mirrored;
  mirrored.direction = Eigen::Vector3d(-1, 1, 1).asDiagonal();
  mirrored.spacing = Vec3(0.7, 0.7, 2.5);
  std::vector<SliceLoop> loops;
  for (int k = 0; k < 3; ++k) loops.push_back({k, circle({0, 0}, 10, 24)});
  const PointCloud cloud = makeCloud(loops, mirrored);
  std::vector<PointId> cluster(cloud.size());
  for (PointId p = 0; p < cloud.size(); ++p) cluster[p] = p;
  const Patch patch = buildPatch(cloud, cluster);
  EXPECT_EQ(patch.triangles.size(), 2u * 48u);
  EXPECT_EQ(outwardFraction(cloud, patch, {0, 0}), 1.0);
}

TEST(OneToOne, ClosedLoopsOfDifferentSizesCloseTheRing) {
  const PointCloud cloud = makeCloud(
      {{0, circle({0, 0}, 10, 24)}, {1, circle({0, 0}, 10, 30, 5.0)}, {2, circle({0, 0}, 10, 24)}});
  std::vector<PointId> cluster(cloud.size());
  for (PointId p = 0; p < cloud.size(); ++p) cluster[p] = p;
  PatchStats stats;
  const Patch patch = buildPatch(cloud, cluster, {}, &stats);
  EXPECT_EQ(patch.triangles.size(), (24u + 30u) * 2u);
  EXPECT_TRUE(isSoundPatch(cloud, patch, cluster));
  EXPECT_EQ(stats.boundaryEdges, 48u);
  EXPECT_EQ(outwardFraction(cloud, patch, {0, 0}), 1.0);
}

TEST(OneToOne, DirectCallOrientsLowerEdgeTrianglesAsLowerLowerUpper) {
  const PointCloud cloud = twoCircles(24, 24);
  const Polyline lower{run(cloud, 0, 0, 2), false, 0, 0};
  const Polyline upper{run(cloud, 1, 0, 1), false, 1, 1};
  const auto triangles = sewOneToOne(cloud, lower, upper, {});
  ASSERT_EQ(triangles.size(), 1u);
  EXPECT_EQ(triangles[0], (Triangle{0, 1, 24}));
}

}  // namespace
}  // namespace fm::test
