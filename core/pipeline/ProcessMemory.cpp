#include "core/pipeline/ProcessMemory.h"

#include <malloc.h>

// Built with a sanitizer, malloc is the sanitizer's: glibc's settings would not apply to it.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define FRAGMESH_OWN_MALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define FRAGMESH_OWN_MALLOC 0
#endif
#endif
#if !defined(FRAGMESH_OWN_MALLOC) && defined(__GLIBC__)
#define FRAGMESH_OWN_MALLOC 1
#endif

namespace fm {

bool keepFreedMemoryForReuse() {
#if FRAGMESH_OWN_MALLOC
  // Blocks under 1 GiB come from the heap, not a mapping of their own (by default glibc maps
  // those over 128 KiB, raising that to 32 MiB as it sees them freed; 002's 63 MB piece masks
  // stay over it): one freed stays in the heap for the next. A block over 1 GiB (a huge volume)
  // is still mapped and given back whole when freed. Setting a threshold turns the adjustment
  // off for both, so the trim threshold is raised with it: the default 128 KiB would hand back
  // the top of the heap at every free. glibc maps a block when the heap cannot grow, so an
  // allocation never fails for this.
  constexpr int kGiB = 1 << 30;
  const bool heapBlocks = mallopt(M_MMAP_THRESHOLD, kGiB) == 1;
  const bool keepTop = mallopt(M_TRIM_THRESHOLD, kGiB) == 1;
  return heapBlocks && keepTop;
#else
  return false;
#endif
}

}  // namespace fm
