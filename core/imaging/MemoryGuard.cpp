#include "core/imaging/MemoryGuard.h"

#include "core/geometry/Error.h"

#include <fstream>
#include <sstream>

namespace fm {

std::uint64_t availableMemoryBytes() {
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  std::uint64_t kb = 0;
  std::string unit;
  while (meminfo >> key >> kb >> unit)
    if (key == "MemAvailable:") return kb * 1024;
  return 0;
}

void checkMemory(std::uint64_t bytes, std::uint64_t limitBytes, const std::string& what) {
  std::uint64_t limit = limitBytes;
  if (limit == 0) limit = availableMemoryBytes() / 2;
  if (limit == 0 || bytes <= limit) return;
  std::ostringstream msg;
  msg << "'" << what << "' needs " << bytes / (1u << 20) << " MiB for its voxels, more than the "
      << limit / (1u << 20) << " MiB this machine can give; crop or downsample the volume first";
  throw InputError(msg.str());
}

}  // namespace fm
