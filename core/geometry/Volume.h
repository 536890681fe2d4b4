#pragma once
/// @file Volume.h
/// A plain voxel grid, for code that must not depend on ITK (the phantom generator, the engine's
/// tests). The imaging stage converts it to and from ITK images.
#include "core/geometry/Contours.h"

#include <array>
#include <cstdint>
#include <vector>

namespace fm {

/// Voxels in x-fastest order: index = i + size[0] * (j + size[1] * k).
template <typename T>
struct VoxelGrid {
  std::array<int, 3> size{0, 0, 0};
  GridFrame frame;
  std::vector<T> voxels;

  std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(size[0]) *
               (static_cast<std::size_t>(j) + static_cast<std::size_t>(size[1]) * k);
  }
  T& at(int i, int j, int k) { return voxels[index(i, j, k)]; }
  const T& at(int i, int j, int k) const { return voxels[index(i, j, k)]; }
  std::size_t count() const {
    return static_cast<std::size_t>(size[0]) * size[1] * static_cast<std::size_t>(size[2]);
  }
};

using HuGrid = VoxelGrid<float>;             ///< CT values in Hounsfield units
using LabelGrid = VoxelGrid<std::uint16_t>;  ///< 0 = background, otherwise a fragment label

}  // namespace fm
