#include "core/sewing/HalfEdgeGuard.h"

#include <algorithm>
#include <vector>

namespace fm {

bool HalfEdgeGuard::tryAdd(std::span<const Triangle> batch) {
  std::vector<std::uint64_t> added;
  added.reserve(batch.size() * 3);
  bool ok = true;
  for (const Triangle& t : batch) {
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
      ok = false;
      break;
    }
    if (triangles_.count(sorted(t)) != 0) {
      ok = false;
      break;
    }
    for (int e = 0; e < 3 && ok; ++e) {
      const std::uint64_t k = key(t[e], t[(e + 1) % 3]);
      if (!used_.insert(k).second)
        ok = false;
      else
        added.push_back(k);
    }
    if (!ok) break;
  }
  if (!ok) {
    for (std::uint64_t k : added) used_.erase(k);
    return false;
  }
  for (const Triangle& t : batch) triangles_.insert(sorted(t));
  return true;
}

void HalfEdgeGuard::remove(std::span<const Triangle> batch) {
  for (const Triangle& t : batch) {
    for (int e = 0; e < 3; ++e) used_.erase(key(t[e], t[(e + 1) % 3]));
    triangles_.erase(sorted(t));
  }
}

Triangle HalfEdgeGuard::sorted(Triangle t) {
  std::sort(t.begin(), t.end());
  return t;
}

}  // namespace fm
