#include "core/imaging/Segmentation.h"

#include "LabelMaps.h"
#include "core/geometry/Error.h"
#include "core/imaging/ContourExtraction.h"
#include "core/imaging/FragmentSeparation.h"
#include "core/phantom/Phantom.h"

#include <gtest/gtest.h>

namespace fm {
namespace {

Phantom smallPhantom(PhantomKind kind) {
  PhantomOptions o;
  o.kind = kind;
  o.size = {96, 96, 48};
  o.spacingMm = Vec3(0.9, 0.9, 1.6);
  return makePhantom(o);
}

TEST(Segmentation, PatellaIsOneFragmentMatchingTheTruth) {
  const Phantom p = smallPhantom(PhantomKind::Patella);
  const Segmentation s = segmentFragments(*toItkImage(p.ct), {});
  ASSERT_EQ(s.fragments.size(), 1u);
  const auto dice = compareWithTruth(*s.labels, *toItkImage(p.truth));
  ASSERT_EQ(dice.size(), 1u);
  EXPECT_GT(dice[0].dice, 0.93);
}

TEST(Segmentation, LongBoneFragmentsApartAreSeparateComponents) {
  PhantomOptions o;  // the default grid: smaller ones shrink the long bone too much
  o.kind = PhantomKind::LongBone;
  const Phantom p = makePhantom(o);
  const Segmentation s = segmentFragments(*toItkImage(p.ct), {});
  EXPECT_EQ(s.fragments.size(), p.fragments.size());
  for (const DiceMatch& m : compareWithTruth(*s.labels, *toItkImage(p.truth))) {
    // Large fragments match closely; a small shaft piece is dominated by partial volume at its
    // fracture ends, where the open medullary canal is not filled slice by slice.
    EXPECT_GT(m.dice, m.truthMm3 > 10000 ? 0.9 : 0.6)
        << m.truthLabel << " " << m.truthMm3 << " mm3";
    EXPECT_NE(m.matchedLabel, 0);
  }
  for (std::size_t f = 1; f < s.fragments.size(); ++f)
    EXPECT_GE(s.fragments[f - 1].voxels, s.fragments[f].voxels);
}

TEST(Segmentation, HoleFillingRemovesInnerContours) {
  const Phantom p = smallPhantom(PhantomKind::Patella);
  const auto ct = toItkImage(p.ct);
  SegmentationOptions noFill;
  noFill.fillHolesPerSlice = false;
  const auto filled = extractContours(*segmentFragments(*ct, {}).labels, {});
  const auto raw = extractContours(*segmentFragments(*ct, noFill).labels, {});
  std::size_t filledInner = 0, rawInner = 0;
  for (const auto& f : filled) filledInner += f.inner.size();
  for (const auto& f : raw) rawInner += f.inner.size();
  EXPECT_EQ(filledInner, 0u);
  EXPECT_GT(rawInner, 0u) << "the phantom's marrow pockets leave holes below the threshold";
}

TEST(Segmentation, TouchingPhantomFragmentsAreSeparatedAtAHighContact) {
  // The phantom's two fragments rest on each other over half the fracture surface (contact ratio
  // about 1.5, nearly a plane cut through one bone): the default keeps them one fragment, a
  // contact of 1.6 separates them.
  const Phantom p = smallPhantom(PhantomKind::Touching);
  const auto ct = toItkImage(p.ct);
  SegmentationOptions plain;
  plain.separationContact = 0;
  ASSERT_EQ(segmentFragments(*ct, plain).fragments.size(), 1u) << "a plain threshold fuses them";
  SegmentationOptions o;
  o.separationContact = 1.6;
  const Segmentation s = segmentFragments(*ct, o);
  EXPECT_EQ(s.fragments.size(), 2u);
  const auto dice = compareWithTruth(*s.labels, *toItkImage(p.truth));
  ASSERT_EQ(dice.size(), 2u);
  EXPECT_NE(dice[0].matchedLabel, dice[1].matchedLabel);
  for (const DiceMatch& m : dice) EXPECT_GT(m.dice, 0.85) << m.truthLabel;
}

/// Air with bone blocks (1000 HU) at 1 mm: x in [x0, x1), y and z in [lo, hi).
void addBlock(HuGrid& ct, int x0, int x1, int lo, int hi, float hu = 1000.0f) {
  for (int k = lo; k < hi; ++k)
    for (int j = lo; j < hi; ++j)
      for (int i = x0; i < x1; ++i) ct.at(i, j, k) = hu;
}
HuGrid airGrid(int sx, int s) {
  HuGrid ct;
  ct.size = {sx, s, s};
  ct.voxels.assign(ct.count(), -1000.0f);
  return ct;
}

TEST(Segmentation, BlocksTouchingThroughADarkGapAreTwoFragments) {
  // Two 19 x 20 x 20 blocks with a 1-voxel fracture gap of hematoma (50 HU) between them,
  // bridged by a 4 x 4 patch of bone: a threshold fuses them; the contact (16 mm² against a
  // 7600 mm³ block, ratio 0.04) is far below the default.
  HuGrid ct = airGrid(44, 24);
  addBlock(ct, 2, 21, 2, 22);
  addBlock(ct, 21, 22, 2, 22, 50.0f);
  addBlock(ct, 22, 41, 2, 22);
  for (int k = 10; k < 14; ++k)
    for (int j = 10; j < 14; ++j) ct.at(21, j, k) = 1000.0f;
  const auto image = toItkImage(ct);
  SegmentationOptions plain;
  plain.separationContact = 0;
  ASSERT_EQ(segmentFragments(*image, plain).fragments.size(), 1u);
  const Segmentation s = segmentFragments(*image, {});
  ASSERT_EQ(s.fragments.size(), 2u);
  EXPECT_NEAR(double(s.fragments[0].voxels), 19 * 400 + 8, 16);
  EXPECT_NEAR(double(s.fragments[1].voxels), 19 * 400 + 8, 16);
  EXPECT_NE(s.labels->GetPixel({{5, 12, 12}}), s.labels->GetPixel({{38, 12, 12}}));
}

TEST(Segmentation, ABoneNarrowedAcrossItsWholeSectionStaysOne) {
  // One uniform block (24 x 24 section) with a 4 mm long waist of 20 x 20: the distance map
  // drops by 2 mm there, so the over-segmentation cuts it, but the cut runs across the whole
  // waist (400 mm² against 12 700 mm³, ratio 0.74) and the halves merge back.
  HuGrid ct = airGrid(52, 28);
  addBlock(ct, 2, 24, 2, 26);
  addBlock(ct, 24, 28, 4, 24);
  addBlock(ct, 28, 50, 2, 26);
  const auto image = toItkImage(ct);
  SegmentationOptions off;
  off.separationContact = 0;
  const Segmentation plain = segmentFragments(*image, off);
  ASSERT_EQ(plain.fragments.size(), 1u);
  auto mask = MaskImage::New();
  mask->CopyInformation(plain.labels);
  mask->SetRegions(plain.labels->GetLargestPossibleRegion());
  mask->Allocate();
  for (std::size_t i = 0; i < mask->GetLargestPossibleRegion().GetNumberOfPixels(); ++i)
    mask->GetBufferPointer()[i] = plain.labels->GetBufferPointer()[i] ? 1 : 0;
  EXPECT_GE(labelSizes(*overSegmentBone(*mask)).size(), 2u) << "the watershed cuts the waist";
  const Segmentation s = segmentFragments(*image, {});
  ASSERT_EQ(s.fragments.size(), 1u);
  EXPECT_EQ(s.fragments[0].voxels, plain.fragments[0].voxels);
}

TEST(Segmentation, NoBoneIsAClearError) {
  HuGrid air;
  air.size = {8, 8, 4};
  air.voxels.assign(air.count(), -1000.0f);
  try {
    segmentFragments(*toItkImage(air), {});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no bone"), std::string::npos) << e.what();
  }
}

TEST(Segmentation, SmallFragmentsMergeIntoTheirNeighbourOrVanish) {
  HuGrid ct;
  ct.size = {12, 6, 3};
  ct.voxels.assign(ct.count(), -1000.0f);
  for (int k = 0; k < 3; ++k)
    for (int j = 1; j < 5; ++j)
      for (int i = 1; i < 5; ++i) ct.at(i, j, k) = 1000.0f;  // 48 voxels
  ct.at(8, 2, 1) = 1000.0f;                                  // a speck far away
  SegmentationOptions o;
  o.minFragmentMm3 = 10;
  const Segmentation s = segmentFragments(*toItkImage(ct), o);
  ASSERT_EQ(s.fragments.size(), 1u);
  EXPECT_EQ(s.fragments[0].voxels, 48);
}

}  // namespace
}  // namespace fm
