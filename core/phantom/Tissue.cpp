#include "core/phantom/Tissue.h"

namespace fm {

std::string_view toString(Tissue tissue) {
  switch (tissue) {
    case Tissue::Air:
      return "air";
    case Tissue::SoftTissue:
      return "soft tissue";
    case Tissue::Cortical:
      return "cortical bone";
    case Tissue::Trabecular:
      return "trabecular bone";
    case Tissue::Marrow:
      return "marrow";
  }
  return "unknown";
}

}  // namespace fm
