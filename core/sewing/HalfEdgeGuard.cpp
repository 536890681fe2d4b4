#include "core/sewing/HalfEdgeGuard.h"

#include <algorithm>
#include <vector>

namespace fm {

HalfEdgeGuard::Vertex& HalfEdgeGuard::at(PointId a) {
  if (a >= vertices_.size()) vertices_.resize(std::max<std::size_t>(a + 1, 2 * vertices_.size()));
  return vertices_[a];
}

bool HalfEdgeGuard::hasTriangle(Triangle s) const {
  const Vertex* v = find(s[0]);
  return v && std::find(v->triangles.begin(), v->triangles.end(), std::make_pair(s[1], s[2])) !=
                  v->triangles.end();
}

void HalfEdgeGuard::unlink(PointId a, PointId b) {
  if (a >= vertices_.size()) return;
  auto& heads = vertices_[a].heads;
  if (auto it = std::find(heads.begin(), heads.end(), b); it != heads.end()) {
    *it = heads.back();
    heads.pop_back();
  }
}

bool HalfEdgeGuard::tryAdd(std::span<const Triangle> batch) {
  added_.clear();
  bool ok = true;
  for (const Triangle& t : batch) {
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0] || hasTriangle(sorted(t))) {
      ok = false;
      break;
    }
    for (int e = 0; e < 3 && ok; ++e) {
      const PointId a = t[e], b = t[(e + 1) % 3];
      if (has(a, b)) {
        ok = false;
      } else {
        at(a).heads.push_back(b);
        added_.emplace_back(a, b);
      }
    }
    if (!ok) break;
  }
  if (!ok) {
    for (const auto& [a, b] : added_) unlink(a, b);
    return false;
  }
  for (const Triangle& t : batch) {
    const Triangle s = sorted(t);
    at(s[0]).triangles.emplace_back(s[1], s[2]);
  }
  added_.clear();  // its capacity stays; a copy of the guard copies no stale entries
  return true;
}

void HalfEdgeGuard::remove(std::span<const Triangle> batch) {
  for (const Triangle& t : batch) {
    for (int e = 0; e < 3; ++e) unlink(t[e], t[(e + 1) % 3]);
    const Triangle s = sorted(t);
    if (s[0] >= vertices_.size()) continue;
    auto& tris = vertices_[s[0]].triangles;
    if (auto it = std::find(tris.begin(), tris.end(), std::make_pair(s[1], s[2]));
        it != tris.end()) {
      *it = tris.back();
      tris.pop_back();
    }
  }
}

Triangle HalfEdgeGuard::sorted(Triangle t) {
  std::sort(t.begin(), t.end());
  return t;
}

}  // namespace fm
