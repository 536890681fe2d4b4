#include "core/patches/Polylines.h"

#include "core/geometry/Error.h"
#include "tests/patches/SyntheticCloud.h"

#include <gtest/gtest.h>

namespace fm::test {
namespace {

TEST(Polylines, OpenRunsFollowTheContourAcrossTheIdWrapAndClosedLoopsStartAtTheirSmallestId) {
  const PointCloud cloud = makeCloud({{0, circle({0, 0}, 10, 24)}, {1, circle({0, 0}, 10, 24)}});
  const std::vector<PointId> cluster =
      join({run(cloud, 0, 22, 5), run(cloud, 0, 10, 2), whole(cloud, 1), run(cloud, 0, 0, 1)});
  const auto slices = extractPolylines(cloud, cluster);  // offset 0 twice: ignored
  ASSERT_EQ(slices.size(), 2u);
  EXPECT_EQ(slices[0].slice, 0);
  ASSERT_EQ(slices[0].polylines.size(), 2u);
  EXPECT_EQ(slices[0].polylines[0].points, (std::vector<PointId>{10, 11}));
  EXPECT_EQ(slices[0].polylines[1].points, (std::vector<PointId>{22, 23, 0, 1, 2}));
  EXPECT_FALSE(slices[0].polylines[1].closed);
  ASSERT_EQ(slices[1].polylines.size(), 1u);
  EXPECT_TRUE(slices[1].polylines[0].closed);
  EXPECT_EQ(slices[1].polylines[0].points, whole(cloud, 1));
  EXPECT_EQ(slices[1].polylines[0].contour, 1u);
}

TEST(Polylines, ClosedSequenceIsCutAndRepeatsItsCutPoint) {
  Polyline loop{{5, 6, 7, 8}, true, 0, 0};
  EXPECT_EQ(sewingSequence(loop, 2), (std::vector<PointId>{7, 8, 5, 6, 7}));
  loop.closed = false;
  EXPECT_EQ(sewingSequence(loop), (std::vector<PointId>{5, 6, 7, 8}));
}

TEST(Polylines, IdOutsideTheCloudIsAnInputError) {
  const PointCloud cloud = makeCloud({{0, circle({0, 0}, 10, 8)}});
  const std::vector<PointId> cluster{1, 99};
  EXPECT_THROW(extractPolylines(cloud, cluster), InputError);
}

}  // namespace
}  // namespace fm::test
