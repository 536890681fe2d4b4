#include "core/imaging/RegionMerge.h"

#include "LabelMaps.h"

#include <gtest/gtest.h>

namespace fm {
namespace {

using test::labelMap;

/// Two 2x2x2 cubes, labels 1 and 2, sharing a whole 2x2 face: contact ratio 4 / 8^(2/3) = 1.
LabelImage::Pointer cubesSharingAFace() {
  return labelMap({{"1122", "1122"}, {"1122", "1122"}});
}

/// A 3x3x3 cube (label 1) and a 21-voxel region (label 2) touching through one voxel face:
/// ratio 1 / 21^(2/3) = 0.13.
LabelImage::Pointer cubesTouchingThroughOneFace() {
  const std::vector<std::string> left = {"111...", "111...", "111..."};
  const std::vector<std::string> right = {"...222", "...222", "...222"};
  const std::vector<std::string> touch = {"111...", "111222", "111..."};
  return labelMap({left, touch, left, right, right});
}

TEST(RegionMerge, ContactRatioOfAPlaneCutThroughACube) {
  EXPECT_DOUBLE_EQ(contactRatio(4.0, 8.0), 1.0);
  EXPECT_NEAR(contactRatio(1.0, 0.5), 1.5874, 1e-4);  // a unit cube cut in half
}

TEST(RegionMerge, AWholeFaceMergesBelowItsRatioOnly) {
  auto merged = cubesSharingAFace();
  EXPECT_EQ(mergeByContact(*merged, 0.65), 1u);
  auto apart = cubesSharingAFace();
  EXPECT_EQ(mergeByContact(*apart, 1.01), 2u);
  EXPECT_EQ(apart->GetPixel({{0, 0, 0}}), 1);
  EXPECT_EQ(apart->GetPixel({{3, 1, 1}}), 2);
}

TEST(RegionMerge, ASingleFaceContactKeepsTwoFragments) {
  auto regions = cubesTouchingThroughOneFace();
  EXPECT_EQ(mergeByContact(*regions, 0.65), 2u);
  auto low = cubesTouchingThroughOneFace();
  EXPECT_EQ(mergeByContact(*low, 0.1), 1u);
}

TEST(RegionMerge, BackgroundStaysZeroAndLabelsAreCompact) {
  auto regions = labelMap({{"5.7", "5.7"}});
  EXPECT_EQ(mergeByContact(*regions, 0.65), 2u);
  EXPECT_EQ(regions->GetPixel({{0, 0, 0}}), 1);
  EXPECT_EQ(regions->GetPixel({{1, 0, 0}}), 0);
  EXPECT_EQ(regions->GetPixel({{2, 1, 0}}), 2);
}

}  // namespace
}  // namespace fm
