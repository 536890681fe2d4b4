#pragma once
/// @file Phantom.h
/// The synthetic CT phantom: FragMesh's embedded default input and its test bed. A CT volume of
/// fractured bones in soft tissue, the true fragment labels, and what each fragment should be.
///
/// The bones are implicit solids (see Shapes.h): a cortical shell (1000..1500 HU) around porous
/// trabecular bone (200..400 HU) whose pores and medullary canal hold marrow (-50..50 HU), so a
/// plain bone threshold leaves holes inside the outline, as in real scans. Soft tissue (40 HU)
/// fills an elliptic body around them; air (-1000 HU) is outside. Voxels that straddle a boundary
/// are supersampled (partial volume), then Gaussian noise is added.
///
/// Deterministic: equal options give bit-identical grids on a given platform, whatever the number
/// of threads (each slice draws its noise from its own std::mt19937_64 stream, converted to
/// normal variates by our own Box-Muller transform).
#include "core/geometry/Volume.h"
#include "core/phantom/PhantomOptions.h"
#include "core/phantom/Tissue.h"

#include <cstdint>
#include <string>
#include <vector>

namespace fm {

struct PhantomFragment {
  int label = 0;                   ///< its value in Phantom::truth (1..n)
  std::string name;                ///< anatomical name, e.g. "tibia-proximal"
  double expectedVolumeMm3 = 0.0;  ///< volume of the solid fragment, integrated from its shape
                                   ///< independently of the voxel grid (mm^3)
  std::int64_t voxels = 0;         ///< voxels labelled with it in truth
};

struct Phantom {
  HuGrid ct;          ///< HU, with partial volume and noise
  LabelGrid truth;    ///< fragment label at each voxel centre, 0 elsewhere. Labels the solid
                      ///< fragment (cortex, trabecular bone and the marrow inside its outline):
                      ///< what a segmentation with hole filling should produce
  TissueGrid tissue;  ///< noise-free tissue class at each voxel centre (values of Tissue)
  std::vector<PhantomFragment> fragments;  ///< by label, 1..n
  PhantomOptions options;                  ///< what it was made from
  double scale = 1.0;  ///< size of the bones relative to natural size (< 1: shrunk to fit)
};

/// Builds the phantom of options.kind. The grid is centred on the LPS origin with identity
/// direction: frame.origin = -(size - 1) / 2 * spacing.
/// Cost (one core): about 50 ns per voxel for the body and noise, more inside the bones' boxes;
/// 512 x 512 x 300 takes 4-5 s of CPU (ca. 540 MB for the three grids); 40 x 40 x 24 about 10 ms.
/// @throws InputError for sizes < 8, spacing <= 0, noiseHu < 0, supersampling outside 1..8,
///         longBoneFragments not 2 or 3
Phantom makePhantom(const PhantomOptions& options);

/// Several lines for a log or the CLI: kind, grid, spacing, seed, and each fragment's label,
/// name, expected and voxel volumes.
std::string describe(const Phantom& phantom);

}  // namespace fm
