#include "core/pipeline/Stage.h"

namespace fm {

const char* toString(Stage stage) {
  switch (stage) {
    case Stage::Segmentation:
      return "segmentation";
    case Stage::Contours:
      return "contours";
    case Stage::Tree:
      return "tetra-tree";
    case Stage::Clusters:
      return "clusters";
    case Stage::Patches:
      return "patches";
    case Stage::Sewing:
      return "sewing";
    case Stage::Validation:
      return "validation";
  }
  return "?";
}

}  // namespace fm
