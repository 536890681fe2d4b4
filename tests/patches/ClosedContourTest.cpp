// Paper section 3, second open case: a small contour lies wholly in one cone and must be sewn to
// the next slice's polyline.
#include "core/patches/Patch.h"
#include "tests/patches/PatchInvariants.h"
#include "tests/patches/SyntheticCloud.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace fm::test {
namespace {

std::size_t usedCount(const Patch& patch, const std::vector<PointId>& ids) {
  return static_cast<std::size_t>(std::count_if(ids.begin(), ids.end(), [&](PointId p) {
    return std::none_of(patch.unsewn.begin(), patch.unsewn.end(),
                        [p](const UnsewnPoint& u) { return u.id == p; });
  }));
}

TEST(ClosedContour, WholeLoopBelowAnAlmostWholeContourIsSewnWhole) {
  const PointCloud cloud = makeCloud({{0, circle({0, 0}, 3, 12)}, {1, circle({0, 0}, 3.5, 12)}});
  const auto loop = whole(cloud, 0);
  const auto arc = run(cloud, 1, 0, 11);
  const auto cluster = join({loop, arc});
  PatchStats stats;
  const Patch patch = buildPatch(cloud, cluster, {}, &stats);
  EXPECT_TRUE(isSoundPatch(cloud, patch, cluster));
  EXPECT_TRUE(patch.unsewn.empty());
  EXPECT_EQ(outwardFraction(cloud, patch, {0, 0}), 1.0);
  EXPECT_EQ(stats.closedLoopStrips, 1u);
  EXPECT_EQ(stats.oneToOne, 1u);
}

TEST(ClosedContour, WholeLoopAboveAnOpenArcIsSewnWhole) {
  const PointCloud cloud = makeCloud({{0, circle({0, 0}, 3.5, 12)}, {1, circle({0, 0}, 3, 12)}});
  const auto cluster = join({run(cloud, 0, 3, 11), whole(cloud, 1)});
  const Patch patch = buildPatch(cloud, cluster);
  EXPECT_TRUE(isSoundPatch(cloud, patch, cluster));
  EXPECT_TRUE(patch.unsewn.empty());
  EXPECT_EQ(outwardFraction(cloud, patch, {0, 0}), 1.0);
}

TEST(ClosedContour, LoopFacingAPartialArcKeepsTheRestAsOneBoundaryRun) {
  // The arc covers 0..225 degrees of a larger contour whose remainder is another cone's: the
  // part of the loop facing that remainder is left for the sewing stage, as one contiguous run.
  const PointCloud cloud = makeCloud({{0, circle({0, 0}, 3, 12)}, {1, circle({0, 0}, 4, 16)}});
  const auto loop = whole(cloud, 0);
  const auto arc = run(cloud, 1, 0, 11);
  const auto cluster = join({loop, arc});
  const Patch patch = buildPatch(cloud, cluster);
  EXPECT_TRUE(isSoundPatch(cloud, patch, cluster));
  EXPECT_EQ(outwardFraction(cloud, patch, {0, 0}), 1.0);
  EXPECT_EQ(usedCount(patch, arc), arc.size());
  EXPECT_GE(usedCount(patch, loop), loop.size() / 2);
  std::vector<bool> unsewnOnLoop(loop.size(), false);
  for (const UnsewnPoint& u : patch.unsewn) {
    EXPECT_EQ(u.reason, UnsewnReason::BeyondFinish);
    unsewnOnLoop[u.id - loop.front()] = true;
  }
  int changes = 0;  // a contiguous run around the loop changes state at most twice
  for (std::size_t k = 0; k < loop.size(); ++k) {
    changes += unsewnOnLoop[k] != unsewnOnLoop[(k + 1) % loop.size()];
  }
  EXPECT_LE(changes, 2);
}

}  // namespace
}  // namespace fm::test
