#include "core/sewing/SewingOptions.h"

#include "core/geometry/Error.h"

#include <cmath>
#include <string>

namespace fm {

void validate(const SewingOptions& options) {
  if (!(options.maxGapMm > 0.0) || !std::isfinite(options.maxGapMm))
    throw InputError("sewing: maxGapMm must be a positive distance in mm, got " +
                     std::to_string(options.maxGapMm));
  if (options.maxFallbackLoopVertices < 3)
    throw InputError("sewing: maxFallbackLoopVertices must be at least 3, got " +
                     std::to_string(options.maxFallbackLoopVertices));
  if (options.maxOptimalStripCells < 1)
    throw InputError("sewing: maxOptimalStripCells must be at least 1");
  if (options.repairRounds < 0 || options.repairRounds > 100)
    throw InputError("sewing: repairRounds must be between 0 and 100, got " +
                     std::to_string(options.repairRounds));
  if (!(options.workPerPoint >= 0.0) || !std::isfinite(options.workPerPoint))
    throw InputError("sewing: workPerPoint must be a number of tests per point, 0 or more, got " +
                     std::to_string(options.workPerPoint));
}

}  // namespace fm
