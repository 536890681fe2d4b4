#pragma once
/// @file Tissue.h
/// The tissue classes of the phantom and the Hounsfield values it gives them.
#include "core/geometry/Volume.h"

#include <cstdint>
#include <string_view>

namespace fm {

/// What a point of the phantom is made of. Marrow covers both the trabecular pores and the
/// medullary canal: both lie inside the bone's outline and below a bone threshold.
enum class Tissue : std::uint8_t {
  Air = 0,
  SoftTissue = 1,
  Cortical = 2,
  Trabecular = 3,
  Marrow = 4
};

/// Tissue at each voxel centre (values of Tissue), on the same grid as the CT.
using TissueGrid = VoxelGrid<std::uint8_t>;

/// Readable name of a tissue ("cortical", ...).
std::string_view toString(Tissue tissue);

/// Noise-free HU of each tissue (HU). Textured tissues vary within [min, max].
struct TissueHu {
  float air = -1000.0f;       ///< outside the body
  float softTissue = 40.0f;   ///< muscle and skin around the bones
  float cortexMin = 1000.0f;  ///< compact bone of the shell
  float cortexMax = 1500.0f;
  float trabecularMin = 200.0f;  ///< porous bone of the interior, denser away from the pores
  float trabecularMax = 400.0f;
  float marrowMin = -50.0f;  ///< fatty marrow in the pores and the medullary canal
  float marrowMax = 50.0f;
};

}  // namespace fm
