#pragma once
/// @file PhantomTestSupport.h
/// Phantoms shared by the tests (built once per process) and small grid algorithms to check them.
#include "core/phantom/Phantom.h"

#include <cstdint>
#include <functional>
#include <map>
#include <vector>

namespace fm::test {

/// Grid sizes at which each kind's bones are big enough to check (a few seconds for all kinds).
inline PhantomOptions checkOptions(PhantomKind kind) {
  PhantomOptions o;
  o.kind = kind;
  o.size = kind == PhantomKind::Mixed ? std::array{160, 160, 80} : std::array{96, 96, 64};
  return o;
}

/// The phantom of checkOptions(kind), built on first use.
inline const Phantom& checkPhantom(PhantomKind kind) {
  static std::map<PhantomKind, Phantom> cache;
  auto it = cache.find(kind);
  if (it == cache.end()) it = cache.emplace(kind, makePhantom(checkOptions(kind))).first;
  return it->second;
}

/// FNV-1a over the bytes of a grid's voxels.
template <typename T>
std::uint64_t hashVoxels(const VoxelGrid<T>& grid) {
  std::uint64_t h = 1469598103934665603ull;
  const auto* bytes = reinterpret_cast<const unsigned char*>(grid.voxels.data());
  for (std::size_t i = 0; i < grid.voxels.size() * sizeof(T); ++i)
    h = (h ^ bytes[i]) * 1099511628211ull;
  return h;
}

/// Connected components of the voxels where inside(v) holds. neighbourhood: 6 or 26.
/// @return component id per voxel (-1 where !inside) and the number of components
inline std::pair<std::vector<int>, int> components(const std::array<int, 3>& size,
                                                   const std::function<bool(std::size_t)>& inside,
                                                   int neighbourhood) {
  const std::size_t n = std::size_t(size[0]) * size[1] * size[2];
  std::vector<int> id(n, -1);
  int count = 0;
  std::vector<std::size_t> stack;
  for (std::size_t seed = 0; seed < n; ++seed) {
    if (id[seed] >= 0 || !inside(seed)) continue;
    id[seed] = count;
    stack.push_back(seed);
    while (!stack.empty()) {
      const std::size_t v = stack.back();
      stack.pop_back();
      const int i = int(v % size[0]), j = int(v / size[0] % size[1]),
                k = int(v / size[0] / size[1]);
      for (int dk = -1; dk <= 1; ++dk)
        for (int dj = -1; dj <= 1; ++dj)
          for (int di = -1; di <= 1; ++di) {
            const int manhattan = std::abs(di) + std::abs(dj) + std::abs(dk);
            if (manhattan == 0 || (neighbourhood == 6 && manhattan > 1)) continue;
            const int a = i + di, b = j + dj, c = k + dk;
            if (a < 0 || b < 0 || c < 0 || a >= size[0] || b >= size[1] || c >= size[2]) continue;
            const std::size_t w =
                std::size_t(a) + std::size_t(size[0]) * (b + std::size_t(size[1]) * c);
            if (id[w] >= 0 || !inside(w)) continue;
            id[w] = count;
            stack.push_back(w);
          }
    }
    ++count;
  }
  return {id, count};
}

/// Number of 6-neighbour voxel pairs whose truth labels are two different fragments.
inline std::int64_t labelContacts(const LabelGrid& truth, int labelA, int labelB) {
  std::int64_t contacts = 0;
  for (int k = 0; k < truth.size[2]; ++k)
    for (int j = 0; j < truth.size[1]; ++j)
      for (int i = 0; i < truth.size[0]; ++i) {
        const int a = truth.at(i, j, k);
        if (a == 0) continue;
        const int next[3][3] = {{i + 1, j, k}, {i, j + 1, k}, {i, j, k + 1}};
        for (const auto& n : next) {
          if (n[0] >= truth.size[0] || n[1] >= truth.size[1] || n[2] >= truth.size[2]) continue;
          const int b = truth.at(n[0], n[1], n[2]);
          if (b == 0 || b == a) continue;
          if (labelA == 0 || (std::min(a, b) == std::min(labelA, labelB) &&
                              std::max(a, b) == std::max(labelA, labelB)))
            ++contacts;
        }
      }
  return contacts;
}

}  // namespace fm::test
