#pragma once
/// @file FragmentSeparation.h
/// Splits bone that a threshold fused along fracture lines into fragments: a marker-controlled
/// watershed of the distance-to-surface map, seeded at its h-maxima.
#include "core/imaging/ImageTypes.h"

namespace fm {

/// @param mask  bone mask (0/1)
/// @param depthMm  h of the h-maxima (mm): the minimum thickness excess over a neck for two parts
///                 to be separated
/// @return one label per region (not yet sorted by size), 0 outside the mask
LabelImage::Pointer separateFragments(const MaskImage& mask, double depthMm);

}  // namespace fm
