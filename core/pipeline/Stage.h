#pragma once
/// @file Stage.h
/// The pipeline's stages, in order: a change to one stage's options re-runs it and those after it.
#include <array>
#include <cstddef>

namespace fm {

enum class Stage {
  Segmentation,  ///< CT → fragment labels (skipped when a label map is given)
  Contours,      ///< labels → outer contours per fragment piece
  Tree,          ///< contour points → tetra-tree
  Clusters,      ///< leaf cones → Euclidean clusters (+ isolated-run absorption)
  Patches,       ///< clusters → slice-to-slice patches
  Sewing,        ///< patches → one closed mesh per piece
  Validation,    ///< mesh → report (closed, manifold, self-intersections, ...)
};
inline constexpr std::size_t kStageCount = 7;

/// A readable name ("sewing") for progress, logs and the report.
const char* toString(Stage stage);

inline std::size_t index(Stage s) {
  return static_cast<std::size_t>(s);
}

/// Seconds spent per stage.
using StageSeconds = std::array<double, kStageCount>;

}  // namespace fm
