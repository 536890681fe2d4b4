#include "core/pipeline/ProcessMemory.h"

#include <gtest/gtest.h>

#include <malloc.h>

#include <cstdlib>
#include <cstring>

namespace fm {
namespace {

// A block larger than glibc's largest automatic mapping threshold (32 MiB) is mapped on its own
// and unmapped when freed, unless the allocator was told to keep freed memory: then it is carved
// from the heap and, freed, stays there as free space the next allocation reuses.
TEST(ProcessMemory, AFreedVolumeSizedBlockStaysInTheHeapForReuse) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  EXPECT_FALSE(keepFreedMemoryForReuse());
  GTEST_SKIP() << "malloc is the sanitizer's: glibc's settings do not apply";
#endif
  ASSERT_TRUE(keepFreedMemoryForReuse()) << "glibc refused a setting";
  constexpr std::size_t kBytes = 64u << 20;
  const struct mallinfo2 before = mallinfo2();
  void* volatile block = std::malloc(kBytes);
  ASSERT_NE(block, nullptr);
  std::memset(block, 1, kBytes);
  const struct mallinfo2 held = mallinfo2();
  EXPECT_LT(held.hblkhd, before.hblkhd + kBytes) << "the block was mapped on its own";
  std::free(block);
  const struct mallinfo2 after = mallinfo2();
  EXPECT_GE(after.fordblks, kBytes) << "the freed block went back to the system";
}

}  // namespace
}  // namespace fm
