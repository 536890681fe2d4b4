// Tests on the real CT data of ../shared/data (see its README). Each skips with a message naming
// the folder when the data is absent; CI always has it.
#include "core/geometry/InclusionTest.h"
#include "core/imaging/ContourExtraction.h"
#include "core/imaging/ImageIO.h"
#include "core/imaging/Segmentation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>

namespace fm {
namespace {
namespace fs = std::filesystem;

fs::path dataDir() {
  return fs::path(FRAGMESH_DATA_DIR);
}

#define REQUIRE_DATA(sub)           \
  if (!fs::exists(dataDir() / sub)) \
  GTEST_SKIP() << "real data not found: " << (dataDir() / sub) << " (see ../shared/data/README.md)"

TEST(RealData, AbdomenDicomLoadsAs512x512x20InHU) {
  REQUIRE_DATA("abdomen-dicom");
  const Study s = loadStudy(dataDir() / "abdomen-dicom");
  const auto size = s.ct->GetLargestPossibleRegion().GetSize();
  EXPECT_EQ(size[0], 512u);
  EXPECT_EQ(size[1], 512u);
  EXPECT_EQ(size[2], 20u);
  EXPECT_EQ(s.allSeries.size(), 1u);
  EXPECT_NEAR(s.ct->GetSpacing()[2], 2.0, 1e-3);
  EXPECT_NEAR(s.ct->GetSpacing()[0], 0.977, 1e-3);
  const auto [lo, hi] = valueRange(*s.ct);
  // Air at about -1000 HU and bone above 1000 HU: the rescale to HU was applied (JPEG 2000
  // decoded).
  EXPECT_LT(lo, -900.0f);
  EXPECT_GT(hi, 1000.0f);
}

TEST(RealData, AbdomenNiftiKeepsItsOrientationInLps) {
  REQUIRE_DATA("abdomen-ct");
  const Study s = loadStudy(dataDir() / "abdomen-ct/abdomen_3mm_ct.nii.gz");
  const auto size = s.ct->GetLargestPossibleRegion().GetSize();
  EXPECT_EQ(size[0], 122u);
  EXPECT_EQ(size[1], 101u);
  EXPECT_EQ(size[2], 112u);
  const auto labels =
      loadLabelMap(dataDir() / "abdomen-ct/abdomen_3mm_bone_labels.nii.gz", s.ct.GetPointer());
  EXPECT_GE(labelSizes(*labels).size(), 5u);
}

/// The acceptance checks of the contour stage on pelvis 001 with its ground-truth labels.
TEST(RealData, PelvisContoursAreOuterAndOnPixelEdgeMidpoints) {
  REQUIRE_DATA("pelvis-fracture");
  const Study s = loadStudy(dataDir() / "pelvis-fracture/001_ct.nii.gz");
  const auto labels =
      loadLabelMap(dataDir() / "pelvis-fracture/001_labels.nii.gz", s.ct.GetPointer());
  const auto fragments = extractContours(*labels, {});
  std::set<int> labelsSeen;
  for (const auto& f : fragments) labelsSeen.insert(f.label);
  EXPECT_EQ(labelsSeen, (std::set<int>{1, 11, 13, 21}));
  std::size_t points = 0, pairs = 0;
  for (const FragmentContours& f : fragments) {
    std::map<int, std::vector<const Contour*>> bySlice;
    for (const Contour& c : f.contours) bySlice[c.slice].push_back(&c);
    for (const auto& [slice, contours] : bySlice) {
      for (const Contour* a : contours) {
        EXPECT_GT(signedArea(a->grid), 0.0);
        for (const Vec2& g : a->grid) {
          const double fi = g.x() - std::floor(g.x()), fj = g.y() - std::floor(g.y());
          ASSERT_TRUE((fi == 0.0 && fj == 0.5) || (fi == 0.5 && fj == 0.0))
              << "label " << f.label << " slice " << slice << " vertex " << g.transpose();
          ++points;
        }
        for (const Contour* b : contours) {
          if (a == b) continue;
          ++pairs;
          ASSERT_FALSE(polygonInside(a->grid, b->grid))
              << "label " << f.label << " slice " << slice;
        }
      }
    }
  }
  EXPECT_GT(points, 100000u);
  RecordProperty("contour_points", static_cast<int>(points));
  RecordProperty("contour_pairs_checked", static_cast<int>(pairs));
}

/// Automatic fragments against the ground truth (no labels given). The right hip is apart from the
/// rest and must be found; the fused sacrum / left hip / left fragment are the hard case: their
/// Dice is measured and printed, with a floor that catches regressions.
TEST(RealData, PelvisAutomaticFragmentsAgainstTruth) {
  REQUIRE_DATA("pelvis-fracture");
  const Study s = loadStudy(dataDir() / "pelvis-fracture/001_ct.nii.gz");
  const auto truth =
      loadLabelMap(dataDir() / "pelvis-fracture/001_labels.nii.gz", s.ct.GetPointer());
  const Segmentation seg = segmentFragments(*s.ct, {});
  double sum = 0;
  const auto matches = compareWithTruth(*seg.labels, *truth);
  for (const DiceMatch& m : matches) {
    std::printf("truth %2d -> %2d  %7.1f cm3  Dice %.4f\n", m.truthLabel, m.matchedLabel,
                m.truthMm3 / 1000, m.dice);
    sum += m.dice;
    if (m.truthLabel == 21) {
      EXPECT_GT(m.dice, 0.97);
    }
  }
  std::printf("mean Dice %.4f\n", sum / matches.size());
  EXPECT_GT(sum / matches.size(), 0.5);
}

}  // namespace
}  // namespace fm
