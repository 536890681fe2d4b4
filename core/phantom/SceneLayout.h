#pragma once
/// @file SceneLayout.h
/// Builds the scene of each phantom kind: which bones, where, how they are broken, and how much
/// they are shrunk to fit the grid's physical extent (never enlarged: at clinical grid sizes the
/// bones have their natural size, about that of an adult knee).
#include "core/phantom/PhantomOptions.h"
#include "core/phantom/Scene.h"

namespace fm {

/// The fitted, measured scene of options.kind, centred on the world origin (the grid's centre).
/// Long bones take the grid's z extent up to their natural length; the rest keeps its proportions.
/// @param[in] options  kind, size, spacing, seed, cortexMm, fractureGapMm, longBoneFragments,
///                     volumeSamples are used
/// @throws InputError when longBoneFragments is not 2 or 3
Scene buildScene(const PhantomOptions& options);

}  // namespace fm
