#include "core/pipeline/PipelineOptions.h"

namespace fm {

std::size_t firstChangedStage(const PipelineOptions& a, const PipelineOptions& b) {
  if (!(a.segmentation == b.segmentation)) return index(Stage::Segmentation);
  if (!(a.contours == b.contours)) return index(Stage::Contours);
  if (!(a.tree == b.tree)) return index(Stage::Tree);
  if (a.clusterDistanceMm != b.clusterDistanceMm) return index(Stage::Clusters);
  // Isolated-run absorption happens while clustering, with the patch stage's run length.
  if (a.patches.isolatedRunMaxPoints != b.patches.isolatedRunMaxPoints)
    return index(Stage::Clusters);
  if (!(a.patches == b.patches)) return index(Stage::Patches);
  if (!(a.sewing == b.sewing)) return index(Stage::Sewing);
  if (!(a.validation == b.validation)) return index(Stage::Validation);
  return kStageCount;
}

}  // namespace fm
