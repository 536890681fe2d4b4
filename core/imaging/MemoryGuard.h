#pragma once
/// @file MemoryGuard.h
/// Refuses work that would need more memory than the machine can give, before allocating it.
#include <cstdint>
#include <string>

namespace fm {

/// Bytes of memory the system reports available now (MemAvailable), or 0 when unknown.
std::uint64_t availableMemoryBytes();

/// @throws InputError naming @p what when @p bytes exceeds @p limitBytes, or (limit 0) half of the
/// available memory: the pipeline holds several images of this size at once.
void checkMemory(std::uint64_t bytes, std::uint64_t limitBytes, const std::string& what);

}  // namespace fm
