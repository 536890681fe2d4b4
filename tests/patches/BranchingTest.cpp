#include "core/patches/Branching.h"

#include "core/patches/Patch.h"
#include "tests/patches/PatchInvariants.h"
#include "tests/patches/SyntheticCloud.h"

#include <gtest/gtest.h>

namespace fm::test {
namespace {

PointCloud twoCircles() {
  return makeCloud({{0, circle({0, 0}, 10, 24)}, {1, circle({0, 0}, 10, 24)}});
}

// C = lower 0..180 degrees; A = upper 0..75, B = upper 120..180 (90 and 105 belong to another
// cone). A takes C up to 90 degrees (beyond the 2 mm limit, but nearer A's end than B's start:
// the switch rule); C at 105 degrees is 2.80 mm from B's start, beyond B's limit: boundary.
TEST(OneToTwo, SubPolylinesAreSewnInOrderAndSwitchByThePapersRule) {
  const PointCloud cloud = twoCircles();
  const auto cluster = join({run(cloud, 0, 0, 13), run(cloud, 1, 8, 5), run(cloud, 1, 0, 6)});
  PatchStats stats;
  const Patch patch = buildPatch(cloud, cluster, {}, &stats);
  EXPECT_EQ(patch.triangles.size(), 19u);  // A: 5 + 6 C edges; B: 4 + 4
  ASSERT_EQ(patch.unsewn.size(), 1u);
  EXPECT_EQ(patch.unsewn[0].id, run(cloud, 0, 7, 1)[0]);
  EXPECT_EQ(patch.unsewn[0].reason, UnsewnReason::BeyondFinish);
  EXPECT_TRUE(isSoundPatch(cloud, patch, cluster));
  EXPECT_EQ(outwardFraction(cloud, patch, {0, 0}), 1.0);
  EXPECT_EQ(stats.oneToTwo, 1u);
  EXPECT_EQ(stats.oneToManyStars, 1u);
}

TEST(OneToTwo, SharedPolylineOnTheUpperSliceGivesTheMirrorResult) {
  const PointCloud cloud = twoCircles();
  const auto cluster = join({run(cloud, 1, 0, 13), run(cloud, 0, 8, 5), run(cloud, 0, 0, 6)});
  PatchStats stats;
  const Patch patch = buildPatch(cloud, cluster, {}, &stats);
  EXPECT_EQ(patch.triangles.size(), 19u);
  ASSERT_EQ(patch.unsewn.size(), 1u);
  EXPECT_EQ(patch.unsewn[0].id, run(cloud, 1, 7, 1)[0]);
  EXPECT_TRUE(isSoundPatch(cloud, patch, cluster));
  EXPECT_EQ(outwardFraction(cloud, patch, {0, 0}), 1.0);
  EXPECT_EQ(stats.oneToTwo, 1u);
}

TEST(OneToMany, ThreeSubPolylinesAlongOneAreAllSewn) {
  const PointCloud cloud = twoCircles();
  const auto cluster =
      join({run(cloud, 0, 0, 21), run(cloud, 1, 0, 5), run(cloud, 1, 8, 5), run(cloud, 1, 16, 5)});
  PatchStats stats;
  const Patch patch = buildPatch(cloud, cluster, {}, &stats);
  EXPECT_TRUE(isSoundPatch(cloud, patch, cluster));
  EXPECT_EQ(outwardFraction(cloud, patch, {0, 0}), 1.0);
  for (const UnsewnPoint& u : patch.unsewn) EXPECT_EQ(cloud[u.id].slice, 0);  // leaves whole
  EXPECT_EQ(stats.nToM, 1u);
  EXPECT_EQ(stats.oneToManyStars, 1u);
  EXPECT_EQ(stats.branchEnds, 0u);
}

TEST(OneToMany, ClosedCentreWithTwoArcsAbove) {
  // A whole contour below, two arcs of the contour above (the rest is another cone's).
  const PointCloud cloud = twoCircles();
  const auto cluster = join({whole(cloud, 0), run(cloud, 1, 2, 8), run(cloud, 1, 14, 8)});
  PatchStats stats;
  const Patch patch = buildPatch(cloud, cluster, {}, &stats);
  EXPECT_TRUE(isSoundPatch(cloud, patch, cluster));
  EXPECT_EQ(outwardFraction(cloud, patch, {0, 0}), 1.0);
  for (const UnsewnPoint& u : patch.unsewn) EXPECT_EQ(cloud[u.id].slice, 0);
  EXPECT_EQ(stats.oneToTwo, 1u);
  EXPECT_EQ(stats.closedLoopStrips, 1u);
}

}  // namespace
}  // namespace fm::test
