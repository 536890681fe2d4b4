#include "core/geometry/PointCloud.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace fm
