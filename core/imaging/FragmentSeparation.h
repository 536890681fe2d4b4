#pragma once
/// @file FragmentSeparation.h
/// Splits bone that a threshold fused along fracture lines and joints into fragments: the bone
/// mask is over-segmented by a watershed of its distance-to-surface map, then neighbouring
/// regions are merged back unless they touch through a small contact (mergeByContact).
#include "core/imaging/ImageTypes.h"

namespace fm {

/// Watershed depth of the over-segmentation (mm): basins of the distance map shallower than this
/// merge into their neighbour. Small enough that a fracture contact between two fragments is
/// almost always a region boundary (pelvis 001 and 002: the best possible merge of its regions
/// reaches Dice 0.99 per fragment), large enough that the regions stay in the thousands.
inline constexpr double kOverSegmentationDepthMm = 1.0;

/// @param mask  bone mask (0/1)
/// @return one label per watershed region of the distance-to-surface map (each a connected piece
///         of the mask), 0 outside the mask; labels are not sorted by size
LabelImage::Pointer overSegmentBone(const MaskImage& mask);

/// The over-segmentation of @p mask merged by contact (see mergeByContact).
/// @param minContact  see SegmentationOptions::separationContact; must be > 0
/// @return one label per fragment (not yet sorted by size), 0 outside the mask
LabelImage::Pointer separateFragments(const MaskImage& mask, double minContact);

}  // namespace fm
