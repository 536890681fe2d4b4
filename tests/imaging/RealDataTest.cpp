// Tests on the real CT data of ../shared/data (see its README). Each skips with a message naming
// the folder when the data is absent; CI always has it.
#include "core/geometry/InclusionTest.h"
#include "core/imaging/ContourExtraction.h"
#include "core/imaging/ImageIO.h"
#include "core/imaging/Segmentation.h"

#include "SameContours.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <thread>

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

/// Mean Dice of the automatic fragments of one pelvis against its ground truth (one to one),
/// printed per truth label; @p worst receives the lowest Dice.
double pelvisDice(const std::string& pelvis, const SegmentationOptions& options, double& worst) {
  const Study s = loadStudy(dataDir() / ("pelvis-fracture/" + pelvis + "_ct.nii.gz"));
  const auto truth =
      loadLabelMap(dataDir() / ("pelvis-fracture/" + pelvis + "_labels.nii.gz"), s.ct.GetPointer());
  const Segmentation seg = segmentFragments(*s.ct, options);
  double sum = 0;
  worst = 1;
  const auto matches = compareWithTruth(*seg.labels, *truth);
  for (const DiceMatch& m : matches) {
    std::printf("%s at %.0f HU, contact %.2f: truth %2d -> %2d  %7.1f cm3  Dice %.4f\n",
                pelvis.c_str(), options.thresholdHu, options.separationContact, m.truthLabel,
                m.matchedLabel, m.truthMm3 / 1000, m.dice);
    sum += m.dice;
    worst = std::min(worst, m.dice);
  }
  std::printf("%s mean Dice %.4f over %zu fragments\n", pelvis.c_str(), sum / matches.size(),
              seg.fragments.size());
  return sum / matches.size();
}

/// Automatic fragments against the ground truth (no labels given). The sacrum, the hips and the
/// fracture fragments that a threshold fuses along the joints and fracture lines are separated
/// by the default contact ratio. These CTs are masked to bone and their trabecular bone is thin
/// (median 190-300 HU), so 100 HU keeps it: there both pelves reach Dice 0.96+ per fragment
/// (measured 0.987 and 0.990 mean). A separation regression drops a fragment to 0 or 0.4.
TEST(RealData, PelvisAutomaticFragmentsAgainstTruth) {
  REQUIRE_DATA("pelvis-fracture");
  SegmentationOptions o;
  o.thresholdHu = 100;
  for (const char* pelvis : {"001", "002"}) {
    double worst = 0;
    EXPECT_GT(pelvisDice(pelvis, o, worst), 0.98) << pelvis;
    EXPECT_GT(worst, 0.95) << pelvis;
  }
}

/// At the default 200 HU half of pelvis 001's trabecular bone is lost before separation (the best
/// merge of its over-segmentation reaches 0.82): 002 still separates, 001 keeps its left hip and
/// its fracture fragment fused (measured mean 0.61 and 0.98).
TEST(RealData, PelvisAutomaticFragmentsAtTheDefaultThreshold) {
  REQUIRE_DATA("pelvis-fracture");
  double worst = 0;
  EXPECT_GT(pelvisDice("001", {}, worst), 0.58);
  EXPECT_GT(pelvisDice("002", {}, worst), 0.97);
  EXPECT_GT(worst, 0.9);
}

/// Contour extraction with its slices on every core gives the serial contours bit for bit.
TEST(RealData, PelvisParallelContoursAreTheSerialOnes) {
  REQUIRE_DATA("pelvis-fracture");
  const Study s = loadStudy(dataDir() / "pelvis-fracture/001_ct.nii.gz");
  const auto labels =
      loadLabelMap(dataDir() / "pelvis-fracture/001_labels.nii.gz", s.ct.GetPointer());
  auto timed = [&](int threads, double& seconds) {
    const auto start = std::chrono::steady_clock::now();
    auto contours = extractContours(*labels, {}, threads);
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return contours;
  };
  double serialSeconds = 0, parallelSeconds = 0;
  const auto serial = timed(1, serialSeconds);
  const auto parallel = timed(0, parallelSeconds);
  std::printf("pelvis 001 contours: serial %.2f s, %u threads %.2f s\n", serialSeconds,
              std::thread::hardware_concurrency(), parallelSeconds);
  test::expectSameContours(parallel, serial);
}

}  // namespace
}  // namespace fm
