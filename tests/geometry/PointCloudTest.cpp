#include "core/geometry/PointCloud.h"

#include "core/geometry/Error.h"

#include <gtest/gtest.h>

#include <limits>

namespace fm {
namespace {

Contour ring(int slice, int n) {
  Contour c;
  c.slice = slice;
  for (int i = 0; i < n; ++i) {
    c.points.emplace_back(i, 0, slice);
    c.grid.emplace_back(i, 0);
  }
  return c;
}

TEST(PointCloud, IdsAndNeighboursFollowContours) {
  FragmentContours f;
  f.contours = {ring(0, 4), ring(1, 2), ring(1, 3)};  // the 2-point contour bounds nothing
  const PointCloud cloud = makePointCloud(f);
  ASSERT_EQ(cloud.size(), 7u);
  ASSERT_EQ(cloud.contourCount(), 2u);
  EXPECT_EQ(cloud.contourStart[1], 4u);
  EXPECT_EQ(cloud[0].prev, 3u);
  EXPECT_EQ(cloud[3].next, 0u);
  EXPECT_EQ(cloud[4].prev, 6u);
  EXPECT_EQ(cloud[6].next, 4u);
  EXPECT_EQ(cloud[5].slice, 1);
  EXPECT_EQ(cloud[5].contour, 1u);
}

// Found by fuzzing (tests/fuzz/regressions/fuzz_contours): input the engine's exact predicates
// cannot work with is refused here, with a message, instead of failing deep in the sewing.
TEST(PointCloud, RefusesRepeatedOrTouchingPoints) {
  FragmentContours f;
  f.contours = {ring(0, 4)};
  f.contours[0].points[2] = f.contours[0].points[1];
  EXPECT_THROW(makePointCloud(f), InputError);
  f.contours = {ring(0, 4), ring(0, 3)};  // the second contour touches the first everywhere
  EXPECT_THROW(makePointCloud(f), InputError);
}

TEST(PointCloud, RefusesBrokenFramesAndPoints) {
  FragmentContours f;
  f.contours = {ring(0, 4), ring(1, 4)};
  EXPECT_NO_THROW(makePointCloud(f));
  f.frame.spacing.z() = 0;
  EXPECT_THROW(makePointCloud(f), InputError);
  f.frame = {};
  f.frame.direction.col(2).setZero();
  EXPECT_THROW(makePointCloud(f), InputError);
  f.frame = {};
  f.contours[1].points[0].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(makePointCloud(f), InputError);
}

}  // namespace
}  // namespace fm
