#pragma once
/// @file Segmentation.h
/// CT → bone mask → one label per fragment.
#include "core/imaging/ImageTypes.h"

#include <cstdint>
#include <vector>

namespace fm {

struct SegmentationOptions {
  /// Bone threshold (HU). Cortical bone is 700–2000 HU and dense trabecular bone 200–700 HU, while
  /// soft tissue, fat and blood stay below ~100 HU; bone-segmentation studies put the bone cut at
  /// 200–300 HU. 200 keeps more of the trabecular interior of flat bones (on the pelvis of
  /// ../shared/data the right hip's Dice against its true label is 0.98 at 200 HU, 0.92 at 250)
  /// and stays above contrast-free soft tissue and blood.
  double thresholdHu = 200.0;
  /// Fill holes slice by slice (marrow and porous trabecular pockets enclosed by cortex): the
  /// method keeps outer contours only, and a filled slice gives the same outer contour faster.
  bool fillHolesPerSlice = true;
  /// Fragment separation depth (mm): two bone regions joined by a neck are separated when each is
  /// at least this much thicker (in distance-to-surface) than the neck between them. Seeds are
  /// the h-maxima of the distance map with h = this; 0 turns separation off (plain components).
  double separationMm = 0.0;
  /// Fragments smaller than this (mm³) are merged into the fragment they touch most, or dropped
  /// when they touch none (bone dust, noise).
  double minFragmentMm3 = 500.0;

  bool operator==(const SegmentationOptions&) const = default;
};

struct FragmentInfo {
  int label = 0;  ///< 1 = largest
  std::int64_t voxels = 0;
  double volumeMm3 = 0;
};

struct Segmentation {
  LabelImage::Pointer labels;           ///< on the CT's grid; 0 = background
  std::vector<FragmentInfo> fragments;  ///< sorted by size, largest first
};

/// Segments the bone of @p ct and separates it into fragments.
/// @throws InputError when no voxel reaches the threshold (no bone in the study).
Segmentation segmentFragments(const HuImage& ct, const SegmentationOptions& options);

/// The sizes of the labels of a label map (label 0 excluded), largest first.
std::vector<FragmentInfo> labelSizes(const LabelImage& labels);

/// Dice overlap of each ground-truth label with the automatic label that overlaps it most.
struct DiceMatch {
  int truthLabel = 0;
  int matchedLabel = 0;  ///< 0 when nothing overlaps
  double dice = 0;
  double truthMm3 = 0;
};
std::vector<DiceMatch> compareWithTruth(const LabelImage& labels, const LabelImage& truth);

}  // namespace fm
