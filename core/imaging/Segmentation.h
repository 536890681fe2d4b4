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
  /// Fragment separation: the smallest contact ratio at which two touching parts of the bone
  /// are one fragment (dimensionless, see contactRatio()). The bone is over-segmented by a
  /// watershed of its distance map, and neighbouring regions merge back, most touching first,
  /// while their shared boundary area is at least this times (smaller volume)^(2/3). A fracture
  /// fragment resting on its neighbour, or a joint, touches through a small patch; a watershed cut
  /// through one bone runs across its whole section. On the two pelves of ../shared/data (at
  /// 100 HU) the joints touch at ratios below 0.05, the fracture fragments at up to 0.57, and the
  /// cuts inside one bone are at 0.7 and up: every value from 0.6 to 0.7 separates all fragments
  /// of both. 0 turns separation off (plain connected components). A bone with a true neck
  /// narrower than this (a femoral head on a thin neck) is split too.
  double separationContact = 0.65;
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

/// @p mask with the holes of each axial slice filled: background pixels that are not 4-connected
/// to the slice's border become foreground. This is the region a slice's outer contours bound
/// (ContourExtraction joins diagonal pixels, so its background is 4-connected), which is what the
/// meshing engine sees of the slice once inner contours are removed.
MaskImage::Pointer fillHolesPerSlice(const MaskImage& mask);

/// The sizes of the labels of a label map (label 0 excluded), largest first.
std::vector<FragmentInfo> labelSizes(const LabelImage& labels);

/// Dice overlap of each ground-truth label with the automatic label matched to it. Matching is
/// one to one: the (truth, automatic) pairs are taken by decreasing Dice, and a label already
/// taken on either side is skipped, so one automatic fragment is never claimed by two truth
/// labels (a truth label left without one has matchedLabel 0 and Dice 0).
struct DiceMatch {
  int truthLabel = 0;
  int matchedLabel = 0;  ///< 0 when nothing overlaps
  double dice = 0;
  double truthMm3 = 0;
};
std::vector<DiceMatch> compareWithTruth(const LabelImage& labels, const LabelImage& truth);

}  // namespace fm
