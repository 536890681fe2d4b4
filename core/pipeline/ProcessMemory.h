#pragma once
/// @file ProcessMemory.h
/// How the process's allocator treats the large blocks the pipeline frees and allocates again.

namespace fm {

/// Makes the C allocator keep freed memory for reuse instead of returning it to the system:
/// every block comes from the heap (none mapped on its own) and the heap's top is given back
/// only past 1 GiB free. Call once, first thing in main(), before any thread starts.
///
/// The pipeline frees and allocates volume-sized buffers (masks, distance images, edge tables
/// and crossing searches over a few hundred thousand triangles) at every stage and every re-run.
/// glibc by default maps such a block on its own, or trims the heap after it, and gives it back
/// when freed, so the next stage's buffer of the same size is fresh pages again: the kernel
/// zeroes each 4 KiB page on its first touch. That cost 0.27 s of the 0.90 s that 002 label 21
/// took from contours to a closed mesh (docs/benchmarks.md). Peak resident memory is unchanged:
/// the memory kept is what the pipeline had in use at its peak.
/// Returns false when the allocator refused a setting (one that is not glibc's, such as a
/// sanitizer's): nothing is changed then that matters for correctness.
bool keepFreedMemoryForReuse();

}  // namespace fm
