#include "core/patches/PatchOptions.h"

#include "core/geometry/Error.h"

#include <string>

namespace fm {

void validate(const PatchOptions& options) {
  if (!(options.finishFactor > 0.0)) {
    throw InputError("Patch option finishFactor must be positive (got " +
                     std::to_string(options.finishFactor) + "); the paper uses 2.");
  }
  if (!(options.maxPairMeanDistanceMm > 0.0)) {
    throw InputError("Patch option maxPairMeanDistanceMm must be positive (got " +
                     std::to_string(options.maxPairMeanDistanceMm) +
                     " mm); use a value above the slice spacing.");
  }
  if (options.isolatedRunMaxPoints < 0) {
    throw InputError("Patch option isolatedRunMaxPoints must be 0 or more (got " +
                     std::to_string(options.isolatedRunMaxPoints) + ").");
  }
}

}  // namespace fm
