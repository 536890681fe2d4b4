#include "core/imaging/RegionMerge.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <queue>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

namespace fm {
namespace {

/// The region adjacency graph: region volumes and, per region, the area shared with each
/// neighbour. Index 0 (background) is unused.
struct AdjacencyGraph {
  std::vector<double> volumeMm3;
  std::vector<std::map<int, double>> sharedMm2;
};

AdjacencyGraph adjacencyOf(const LabelImage& regions) {
  const auto size = regions.GetLargestPossibleRegion().GetSize();
  const auto spacing = regions.GetSpacing();
  const std::size_t sx = size[0], sxy = size[0] * size[1], n = sxy * size[2];
  const std::uint16_t* l = regions.GetBufferPointer();
  const int labels = 1 + *std::max_element(l, l + n);
  const std::size_t step[3] = {1, sx, sxy};
  const double faceMm2[3] = {spacing[1] * spacing[2], spacing[0] * spacing[2],
                             spacing[0] * spacing[1]};
  std::vector<std::int64_t> voxels(labels, 0);
  std::unordered_map<std::uint32_t, double> shared;  // (low label << 16 | high label) -> mm²
  for (std::size_t k = 0, idx = 0; k < size[2]; ++k)
    for (std::size_t j = 0; j < size[1]; ++j)
      for (std::size_t i = 0; i < size[0]; ++i, ++idx) {
        const std::uint16_t a = l[idx];
        if (!a) continue;
        ++voxels[a];
        const bool inside[3] = {i + 1 < size[0], j + 1 < size[1], k + 1 < size[2]};
        for (int d = 0; d < 3; ++d) {
          if (!inside[d]) continue;
          const std::uint16_t b = l[idx + step[d]];
          if (!b || b == a) continue;
          shared[a < b ? std::uint32_t(a) << 16 | b : std::uint32_t(b) << 16 | a] += faceMm2[d];
        }
      }
  AdjacencyGraph g;
  const double voxelMm3 = spacing[0] * spacing[1] * spacing[2];
  g.volumeMm3.resize(labels);
  for (int r = 0; r < labels; ++r) g.volumeMm3[r] = double(voxels[r]) * voxelMm3;
  g.sharedMm2.resize(labels);
  for (const auto& [key, area] : shared) {
    const int a = int(key >> 16), b = int(key & 0xffff);
    g.sharedMm2[a][b] = area;
    g.sharedMm2[b][a] = area;
  }
  return g;
}

}  // namespace

double contactRatio(double sharedAreaMm2, double smallerVolumeMm3) {
  return sharedAreaMm2 / std::cbrt(smallerVolumeMm3 * smallerVolumeMm3);
}

std::size_t mergeByContact(LabelImage& regions, double minContact) {
  assert(minContact >= 0);
  AdjacencyGraph g = adjacencyOf(regions);
  const int labels = int(g.volumeMm3.size());
  std::vector<int> parent(labels);
  std::iota(parent.begin(), parent.end(), 0);
  // A queued pair is stale once either region has grown since it was queued.
  std::vector<int> generation(labels, 0);
  using Pair = std::tuple<double, int, int, int, int>;  // ratio, -a, -b, generation a, b
  std::priority_queue<Pair> queue;
  auto push = [&](int a, int b) {
    if (a > b) std::swap(a, b);
    const double ratio = contactRatio(g.sharedMm2[a][b], std::min(g.volumeMm3[a], g.volumeMm3[b]));
    queue.emplace(ratio, -a, -b, generation[a], generation[b]);
  };
  for (int a = 1; a < labels; ++a)
    for (const auto& [b, area] : g.sharedMm2[a])
      if (a < b) push(a, b);

  while (!queue.empty()) {
    const auto [ratio, negA, negB, genA, genB] = queue.top();
    queue.pop();
    if (ratio < minContact) break;
    int keep = -negA, gone = -negB;
    if (generation[keep] != genA || generation[gone] != genB || parent[keep] != keep ||
        parent[gone] != gone)
      continue;
    // Fold the smaller neighbour list into the larger one.
    if (g.sharedMm2[keep].size() < g.sharedMm2[gone].size()) std::swap(keep, gone);
    parent[gone] = keep;
    g.volumeMm3[keep] += g.volumeMm3[gone];
    g.sharedMm2[keep].erase(gone);
    for (const auto& [other, area] : g.sharedMm2[gone]) {
      if (other == keep) continue;
      g.sharedMm2[keep][other] += area;
      g.sharedMm2[other].erase(gone);
      g.sharedMm2[other][keep] = g.sharedMm2[keep][other];
    }
    g.sharedMm2[gone].clear();
    ++generation[keep];
    for (const auto& [other, area] : g.sharedMm2[keep]) push(keep, other);
  }

  auto root = [&](int r) {
    while (parent[r] != r) r = parent[r];
    return r;
  };
  std::vector<std::uint16_t> lut(labels, 0);
  std::vector<std::uint16_t> rootLabel(labels, 0);
  std::size_t count = 0;
  for (int r = 1; r < labels; ++r) {
    if (g.volumeMm3[r] == 0 && parent[r] == r) continue;  // label not present
    const int top = root(r);
    if (!rootLabel[top]) rootLabel[top] = static_cast<std::uint16_t>(++count);
    lut[r] = rootLabel[top];
  }
  std::uint16_t* l = regions.GetBufferPointer();
  const std::size_t n = regions.GetLargestPossibleRegion().GetNumberOfPixels();
  for (std::size_t i = 0; i < n; ++i) l[i] = lut[l[i]];
  return count;
}

}  // namespace fm
