#pragma once
/// @file GridConversion.h
/// Plain voxel grids (core/geometry/Volume.h) to ITK images and back.
#include "core/geometry/Volume.h"
#include "core/imaging/ImageTypes.h"

namespace fm {

HuImage::Pointer toItkImage(const HuGrid& grid);
LabelImage::Pointer toItkImage(const LabelGrid& grid);
LabelGrid toLabelGrid(const LabelImage& image);

}  // namespace fm
