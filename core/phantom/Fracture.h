#pragma once
/// @file Fracture.h
/// A fracture surface that splits a bone into pieces: a plane roughened by smooth noise, so the
/// fracture faces interlock like real ones, with a gap between the two sides that is either
/// uniform (displaced fragments) or opens like a hinge from zero (fragments in contact).
#include "core/phantom/Noise.h"

#include <cstdint>

namespace fm {

/// All lengths in the bone's frame (mm) except the gap terms, which are in world mm: the gap
/// must stay wider than the voxels however much the bone is scaled to fit the grid.
struct FractureSurface {
  Vec3 point = Vec3::Zero();     ///< a point of the mean plane (bone frame, mm)
  Vec3 normal = Vec3::UnitZ();   ///< unit normal of the mean plane, towards the "+" side
  double roughnessMm = 0.8;      ///< amplitude of the surface's deviation from its mean plane
  double roughnessCellMm = 6.0;  ///< feature size of the roughness
  std::uint64_t seed = 0;        ///< selects the roughness field

  double gapMm = 0.0;             ///< uniform gap width between the two sides (world mm)
  Vec3 hingeAxis = Vec3::Zero();  ///< in-plane direction along which a hinge gap opens (unit or 0)
  double hingeSlope = 0.0;  ///< extra half-gap (world mm) per world mm along hingeAxis past point

  /// Signed height of q above the rough surface (bone frame mm, > 0 on the "+" side).
  double height(const Vec3& q) const;

  /// Half the gap width at q (world mm): a piece keeps only points at least this far from the
  /// surface on its side.
  /// @param[in] scale  world mm per bone-frame mm
  double halfGap(const Vec3& q, double scale) const;

  /// Builds the noise field; call after setting seed and roughnessCellMm.
  void prepare();

 private:
  ValueNoise noise_{0, 6.0, 2};
};

}  // namespace fm
