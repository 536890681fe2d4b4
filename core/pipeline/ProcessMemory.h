#pragma once
/// @file ProcessMemory.h
/// How the process's allocator treats the large blocks the pipeline frees and allocates again.

namespace fm {

/// Makes the C allocator keep freed memory for reuse instead of returning it to the system:
/// blocks under 1 GiB come from the heap (none mapped on its own) and the heap's top is given
/// back only past 1 GiB free. Call once, first thing in main(), before any thread starts.
///
/// The pipeline frees and allocates volume-sized buffers (masks, distance images, edge tables
/// and crossing searches over a few hundred thousand triangles) at every stage and every re-run.
/// glibc by default maps such a block on its own, or trims the heap after it, and gives it back
/// when freed, so the next stage's buffer of the same size is fresh pages again: the kernel
/// zeroes each 4 KiB page on its first touch. That cost about 0.3 s of the 0.9 s that 002
/// label 21 took from contours to a closed mesh (docs/benchmarks.md).
///
/// What it costs: memory freed below the heap's top stays with the process, so its resident
/// size stays near its high-water mark (the viewer's too, between studies), and a free block
/// that no later request fits can raise the peak: measured, by under 1 % on the pelves and by
/// 4.6 % on the scaling series' 1 M-point phantom (5 047 -> 5 279 MiB). Threads other than the
/// first allocate from heaps of at most 64 MiB, where glibc still maps larger blocks.
/// Returns false, changing nothing, when malloc is not glibc's (a sanitizer build).
bool keepFreedMemoryForReuse();

}  // namespace fm
