#include "core/imaging/Segmentation.h"

#include "LabelMaps.h"
#include "core/geometry/Error.h"
#include "core/imaging/ContourExtraction.h"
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

TEST(Segmentation, TouchingFragmentsAreSeparatedByTheDistanceWatershed) {
  const Phantom p = smallPhantom(PhantomKind::Touching);
  const auto ct = toItkImage(p.ct);
  ASSERT_EQ(segmentFragments(*ct, {}).fragments.size(), 1u) << "a plain threshold fuses them";
  SegmentationOptions o;
  o.separationMm = 2.0;
  const Segmentation s = segmentFragments(*ct, o);
  EXPECT_GE(s.fragments.size(), 2u);
  const auto dice = compareWithTruth(*s.labels, *toItkImage(p.truth));
  ASSERT_EQ(dice.size(), 2u);
  EXPECT_NE(dice[0].matchedLabel, dice[1].matchedLabel);
  for (const DiceMatch& m : dice) EXPECT_GT(m.dice, 0.8) << m.truthLabel;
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
