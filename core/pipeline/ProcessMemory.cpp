#include "core/pipeline/ProcessMemory.h"

#include <malloc.h>

namespace fm {

bool keepFreedMemoryForReuse() {
#if defined(__GLIBC__)
  // No block gets a mapping of its own: a large one freed stays in the heap for the next. The
  // mapping threshold itself cannot be raised past 32 MiB, below one fragment mask of a large
  // study (002's is 63 MB), so the count of mappings is set to none instead. glibc still maps a
  // block when the heap cannot grow, so an allocation never fails for this.
  const bool noMappings = mallopt(M_MMAP_MAX, 0) == 1;
  // Setting either option fixes both thresholds (no dynamic adjustment), so the trim threshold
  // is raised with it: the default 128 KiB would hand back the top of the heap at every free.
  const bool keepTop = mallopt(M_TRIM_THRESHOLD, 1 << 30) == 1;
  return noMappings && keepTop;
#else
  return false;
#endif
}

}  // namespace fm
