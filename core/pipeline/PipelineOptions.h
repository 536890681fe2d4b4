#pragma once
/// @file PipelineOptions.h
/// Every user-facing option of every stage, grouped per stage. Parameters.h describes them once
/// for the CLI, the viewer's panel and the workspace file.
#include "core/imaging/ContourExtraction.h"
#include "core/imaging/Segmentation.h"
#include "core/mesh/Validate.h"
#include "core/patches/PatchOptions.h"
#include "core/pipeline/Stage.h"
#include "core/sewing/SewingOptions.h"
#include "core/tetratree/TetraTreeOptions.h"

namespace fm {

struct PipelineOptions {
  SegmentationOptions segmentation;
  ContourOptions contours;
  TetraTreeOptions tree;
  /// Euclidean cluster distance (mm); 0 = derived from the grid (clusterOptionsFor: 1.5 x the
  /// largest voxel step), which is what most scans need.
  double clusterDistanceMm = 0.0;
  PatchOptions patches;
  SewingOptions sewing;
  ValidateOptions validation;
};

/// The first stage whose options differ between @p a and @p b (Stage::Validation + 1 as size_t
/// = kStageCount when they are equal).
std::size_t firstChangedStage(const PipelineOptions& a, const PipelineOptions& b);

}  // namespace fm
