#pragma once
/// @file Noise.h
/// Deterministic smooth value noise: the phantom's texture (trabecular pores, cortical density
/// variation) and the roughness of fracture surfaces. A pure function of (seed, position), with no
/// state, so any voxel can be evaluated in any order or thread and gives the same value.
#include "core/geometry/Contours.h"

#include <cstdint>

namespace fm {

/// Lattice value noise: random values on an integer lattice of period cellMm, blended with a
/// quintic (C2) fade, summed over octaves that halve the cell and the amplitude.
class ValueNoise {
 public:
  /// @param[in] seed     selects the random field; equal seeds give equal fields
  /// @param[in] cellMm   lattice spacing of the first octave (mm): the size of the features
  /// @param[in] octaves  number of octaves (>= 1)
  ValueNoise(std::uint64_t seed, double cellMm, int octaves = 1);

  /// Noise value in [0, 1] at p (mm). Its gradient is at most about 1.9 * octaves / cellMm.
  double operator()(const Vec3& p) const;

  double cellMm() const { return cellMm_; }

 private:
  double octave(std::uint64_t seed, double x, double y, double z) const;

  std::uint64_t seed_;
  double cellMm_;
  int octaves_;
};

}  // namespace fm
