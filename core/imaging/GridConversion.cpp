#include "core/imaging/GridConversion.h"

#include <algorithm>

namespace fm {
namespace {

template <typename Image, typename T>
typename Image::Pointer convert(const VoxelGrid<T>& grid) {
  auto image = Image::New();
  typename Image::SizeType size;
  for (int d = 0; d < 3; ++d) size[d] = static_cast<itk::SizeValueType>(grid.size[d]);
  image->SetRegions(size);
  typename Image::PointType origin;
  typename Image::SpacingType spacing;
  typename Image::DirectionType direction;
  for (int r = 0; r < 3; ++r) {
    origin[r] = grid.frame.origin[r];
    spacing[r] = grid.frame.spacing[r];
    for (int c = 0; c < 3; ++c) direction[r][c] = grid.frame.direction(r, c);
  }
  image->SetOrigin(origin);
  image->SetSpacing(spacing);
  image->SetDirection(direction);
  image->Allocate();
  std::copy(grid.voxels.begin(), grid.voxels.end(), image->GetBufferPointer());
  return image;
}

}  // namespace

HuImage::Pointer toItkImage(const HuGrid& grid) {
  return convert<HuImage>(grid);
}
LabelImage::Pointer toItkImage(const LabelGrid& grid) {
  return convert<LabelImage>(grid);
}

LabelGrid toLabelGrid(const LabelImage& image) {
  LabelGrid grid;
  const auto size = image.GetLargestPossibleRegion().GetSize();
  for (int d = 0; d < 3; ++d) grid.size[d] = static_cast<int>(size[d]);
  grid.frame = gridFrameOf(image);
  grid.voxels.assign(image.GetBufferPointer(), image.GetBufferPointer() + grid.count());
  return grid;
}

}  // namespace fm
