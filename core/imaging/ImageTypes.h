#pragma once
/// @file ImageTypes.h
/// The ITK image types the imaging stage works on. Physical coordinates are mm in ITK's LPS frame.
#include "core/geometry/Contours.h"

#include <itkImage.h>

#include <cstdint>

namespace fm {

using HuImage = itk::Image<float, 3>;             ///< CT in Hounsfield units
using LabelImage = itk::Image<std::uint16_t, 3>;  ///< 0 = background, otherwise a fragment label
using MaskImage = itk::Image<std::uint8_t, 3>;    ///< 0 / 1

/// The image's grid as the engine sees it (origin, spacing, direction; LPS mm).
template <typename Image>
GridFrame gridFrameOf(const Image& image) {
  GridFrame f;
  for (int r = 0; r < 3; ++r) {
    f.origin[r] = image.GetOrigin()[r];
    f.spacing[r] = image.GetSpacing()[r];
    for (int c = 0; c < 3; ++c) f.direction(r, c) = image.GetDirection()[r][c];
  }
  return f;
}

}  // namespace fm
