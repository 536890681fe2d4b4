#pragma once
// Tiny hand-made label maps for the imaging tests.
#include "core/imaging/GridConversion.h"

#include <string>
#include <vector>

namespace fm::test {

/// A label map from ASCII art, one string per slice row: '.' = 0, digits = labels.
/// slices[k][j][i]; spacing 1 mm, origin 0, identity direction unless given.
inline LabelImage::Pointer labelMap(const std::vector<std::vector<std::string>>& slices,
                                    const Vec3& spacing = Vec3::Ones()) {
  LabelGrid grid;
  grid.size = {int(slices[0][0].size()), int(slices[0].size()), int(slices.size())};
  grid.frame.spacing = spacing;
  grid.voxels.assign(grid.count(), 0);
  for (int k = 0; k < grid.size[2]; ++k)
    for (int j = 0; j < grid.size[1]; ++j)
      for (int i = 0; i < grid.size[0]; ++i) {
        const char c = slices[k][j][i];
        grid.at(i, j, k) = c == '.' ? 0 : static_cast<std::uint16_t>(c - '0');
      }
  return toItkImage(grid);
}

}  // namespace fm::test
