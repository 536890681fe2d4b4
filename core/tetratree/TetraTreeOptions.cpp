#include "core/tetratree/TetraTreeOptions.h"

#include "core/geometry/Error.h"
#include "core/tetratree/TetraCone.h"

#include <string>

namespace fm {

void validate(const TetraTreeOptions& options) {
  const int deepest = TetraCone::kMaxSubdivisions + 1;
  if (options.maxDepth < 1 || options.maxDepth > deepest) {
    throw InputError("Tetra-tree depth " + std::to_string(options.maxDepth) +
                     " is out of range: choose a maximum depth from 1 to " +
                     std::to_string(deepest) + ".");
  }
}

}  // namespace fm
