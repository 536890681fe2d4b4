#include "core/sewing/SewingResult.h"

namespace fm {

const char* toString(SewKind kind) {
  switch (kind) {
    case SewKind::Patch:
      return "patch";
    case SewKind::Seam:
      return "seam";
    case SewKind::Ring:
      return "ring";
    case SewKind::Branch:
      return "branch";
    case SewKind::Cap:
      return "cap";
    case SewKind::Fallback:
      return "fallback";
  }
  return "unknown";
}

}  // namespace fm
