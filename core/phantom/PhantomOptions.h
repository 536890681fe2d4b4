#pragma once
/// @file PhantomOptions.h
/// What the phantom generator is asked to build. Every field has a default; the defaults give the
/// README's input (a patella, anisotropic like a clinical knee CT) in about a tenth of a second.
#include "core/geometry/Contours.h"
#include "core/phantom/PhantomKind.h"
#include "core/phantom/Tissue.h"

#include <array>
#include <cstdint>

namespace fm {

struct PhantomOptions {
  PhantomKind kind = PhantomKind::Patella;
  std::array<int, 3> size{128, 128, 64};  ///< voxels along i, j, k (each >= 8)
  Vec3 spacingMm{0.7, 0.7, 1.5};          ///< voxel size along i, j, k (mm, > 0)
  std::uint64_t seed = 1;  ///< selects noise, textures and fracture roughness; same seed, same bits
  double noiseHu = 20.0;   ///< standard deviation of the additive Gaussian noise (HU, >= 0)
  /// Samples per axis in voxels that straddle a tissue boundary (1..8): their HU is the mean of
  /// supersampling^3 samples, so edges have partial-volume values as in a real scan.
  int supersampling = 2;
  double cortexMm = 2.0;       ///< cortical shell thickness at natural size (mm); thinner, down to
                               ///< half, when the bones are shrunk to fit a small grid
  double fractureGapMm = 3.0;  ///< gap between displaced fragments (mm); at least 2 voxels
  int longBoneFragments = 3;   ///< fragments of the longbone kind (2 or 3)
  TissueHu hu;                 ///< noise-free HU per tissue
  int threads = 1;             ///< worker threads (0 = all cores); the output does not depend on it
  int volumeSamples = 1 << 17;  ///< integration points per bone for the expected volumes
};

}  // namespace fm
