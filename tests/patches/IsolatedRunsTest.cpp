#include "core/patches/IsolatedRuns.h"

#include "core/geometry/Error.h"
#include "core/patches/Patch.h"
#include "tests/patches/PatchInvariants.h"
#include "tests/patches/SyntheticCloud.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace fm::test {
namespace {

PointCloud tube(int slices, int n) {
  std::vector<SliceLoop> loops;
  for (int k = 0; k < slices; ++k) loops.push_back({k, circle({0, 0}, 10, n)});
  return makeCloud(loops);
}

std::vector<PointId> without(std::vector<PointId> ids, PointId drop) {
  ids.erase(std::remove(ids.begin(), ids.end(), drop), ids.end());
  return ids;
}

// Paper section 3: one point of the middle contour was classified into another cone.
TEST(IsolatedRuns, AbsorbingAStrandedPointHealsTheSplitPolyline) {
  const PointCloud cloud = tube(3, 24);
  const PointId stray = run(cloud, 1, 5, 1)[0];
  std::vector<PointId> all(cloud.size());
  for (PointId p = 0; p < cloud.size(); ++p) all[p] = p;
  std::vector<std::vector<PointId>> clusters{without(all, stray), {stray}};

  const AbsorbResult moved = absorbIsolatedRuns(cloud, clusters, 2);
  EXPECT_EQ(moved.runs, 1u);
  EXPECT_EQ(moved.points, 1u);
  EXPECT_EQ(clusters[0], all);
  EXPECT_TRUE(clusters[1].empty());

  const Patch patch = buildPatch(cloud, clusters[0]);
  EXPECT_EQ(patch.triangles.size(), 2u * 48u);
  EXPECT_TRUE(patch.unsewn.empty());
  EXPECT_TRUE(isSoundPatch(cloud, patch, clusters[0]));
}

TEST(IsolatedRuns, UnabsorbedStrandedPointIsReportedForReclassification) {
  const PointCloud cloud = tube(3, 24);
  const std::vector<PointId> stray = run(cloud, 1, 5, 1);
  PatchStats stats;
  const Patch patch = buildPatch(cloud, stray, {}, &stats);
  EXPECT_TRUE(patch.triangles.empty());
  ASSERT_EQ(patch.unsewn.size(), 1u);
  EXPECT_EQ(patch.unsewn[0].reason, UnsewnReason::IsolatedRun);
  ASSERT_EQ(patch.isolatedRuns.size(), 1u);
  EXPECT_EQ(patch.isolatedRuns[0], stray);
  EXPECT_EQ(stats.isolatedRuns, 1u);
  EXPECT_EQ(stats.isolatedPoints, 1u);
}

TEST(IsolatedRuns, TinyRunBesideALongPolylineIsSetAsideAndDoesNotChangeTheCase) {
  const PointCloud cloud = tube(2, 24);
  const auto tiny = run(cloud, 1, 14, 2);
  const auto cluster = join({run(cloud, 0, 0, 9), run(cloud, 1, 0, 9), tiny});
  PatchStats stats;
  const Patch patch = buildPatch(cloud, cluster, {}, &stats);
  EXPECT_EQ(patch.triangles.size(), 16u);
  EXPECT_TRUE(isSoundPatch(cloud, patch, cluster));
  ASSERT_EQ(patch.unsewn.size(), 2u);
  EXPECT_EQ(patch.unsewn[0].reason, UnsewnReason::IsolatedRun);
  EXPECT_EQ(stats.oneToOne, 1u);
  EXPECT_EQ(stats.isolatedRuns, 1u);

  PatchOptions off;
  off.isolatedRunMaxPoints = 0;
  PatchStats offStats;
  buildPatch(cloud, cluster, off, &offStats);
  EXPECT_EQ(offStats.oneToTwo, 1u);
  EXPECT_EQ(offStats.isolatedRuns, 0u);
}

TEST(IsolatedRuns, TinyRunAloneOnItsSliceIsThePatchEdgeAndIsSewn) {
  const PointCloud cloud = tube(2, 24);
  const auto edge = run(cloud, 1, 3, 2);
  const auto cluster = join({run(cloud, 0, 0, 9), edge});
  const Patch patch = buildPatch(cloud, cluster);
  EXPECT_TRUE(isSoundPatch(cloud, patch, cluster));
  EXPECT_TRUE(patch.isolatedRuns.empty());
  for (const UnsewnPoint& u : patch.unsewn) EXPECT_EQ(cloud[u.id].slice, 0);
  EXPECT_FALSE(patch.triangles.empty());
}

TEST(IsolatedRuns, RunBetweenTwoClustersJoinsTheLongerNeighbour) {
  const PointCloud cloud = tube(1, 24);
  std::vector<std::vector<PointId>> clusters{run(cloud, 0, 0, 10), run(cloud, 0, 10, 1),
                                             run(cloud, 0, 11, 13)};
  const AbsorbResult moved = absorbIsolatedRuns(cloud, clusters, 2);
  EXPECT_EQ(moved.runs, 1u);
  EXPECT_TRUE(clusters[1].empty());
  EXPECT_EQ(clusters[2].size(), 14u);
  EXPECT_EQ(clusters[0].size(), 10u);
}

TEST(IsolatedRuns, RunsLongerThanTheLimitAndUnclusteredNeighboursStay) {
  const PointCloud cloud = tube(1, 24);
  // Cluster 1 is 3 points (above the limit); cluster 2's single point has only points in no
  // cluster on both sides: nothing moves.
  std::vector<std::vector<PointId>> clusters{run(cloud, 0, 0, 10), run(cloud, 0, 10, 3),
                                             run(cloud, 0, 15, 1)};
  const auto before = clusters;
  EXPECT_EQ(absorbIsolatedRuns(cloud, clusters, 2).runs, 0u);
  EXPECT_EQ(clusters, before);
}

TEST(IsolatedRuns, OverlappingClustersAreAnInputError) {
  const PointCloud cloud = tube(1, 8);
  std::vector<std::vector<PointId>> clusters{{0, 1, 2}, {2, 3}};
  EXPECT_THROW(absorbIsolatedRuns(cloud, clusters, 2), InputError);
}

}  // namespace
}  // namespace fm::test
