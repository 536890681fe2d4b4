#include "core/sewing/SlabHoles.h"

#include <algorithm>
#include <limits>
#include <unordered_map>

namespace fm {
namespace {

std::uint64_t key(PointId a, PointId b) {
  return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint64_t>(b);
}

struct OutEdge {
  PointId to;
  int owner;  ///< patch whose rung this half-edge faces, -1 for contour chains
  bool used = false;
};

/// Position of neighbour y in the rotation around c inside the slab, from the side that the
/// fans start on to the side they end on: around a lower vertex from next(c) over the upper
/// points (backward along the contour) to prev(c); around an upper vertex from prev(c) over the
/// lower points (forward) to next(c).
double rotationKey(const PointCloud& cloud, PointId c, PointId y, bool lower) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const ContourPoint& pc = cloud[c];
  if (y == pc.next) return lower ? -kInf : kInf;
  if (y == pc.prev) return lower ? kInf : -kInf;
  const Vec2 t = cloud[pc.next].grid - cloud[pc.prev].grid;
  const double d = (cloud[y].grid - pc.grid).dot(t);
  return lower ? -d : d;
}

}  // namespace

std::vector<SlabHole> findSlabHoles(const PointCloud& cloud, int lowerSlice,
                                    std::span<const std::uint32_t> lowerContours,
                                    std::span<const std::uint32_t> upperContours,
                                    std::span<const Triangle> triangles,
                                    std::span<const int> owner) {
  std::unordered_map<std::uint64_t, int> present;
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int e = 0; e < 3; ++e)
      present.emplace(key(triangles[t][e], triangles[t][(e + 1) % 3]), owner[t]);
  auto has = [&](PointId a, PointId b) { return present.count(key(a, b)) != 0; };

  std::unordered_map<PointId, std::vector<OutEdge>> out;
  auto addMissing = [&](PointId a, PointId b, int who) { out[a].push_back({b, who}); };
  for (std::uint32_t c : lowerContours)
    for (PointId p = cloud.contourStart[c]; p < cloud.contourStart[c + 1]; ++p)
      if (!has(p, cloud[p].next)) addMissing(p, cloud[p].next, -1);
  for (std::uint32_t c : upperContours)
    for (PointId p = cloud.contourStart[c]; p < cloud.contourStart[c + 1]; ++p)
      if (!has(cloud[p].next, p)) addMissing(cloud[p].next, p, -1);
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int e = 0; e < 3; ++e) {
      const PointId x = triangles[t][e], y = triangles[t][(e + 1) % 3];
      const bool contourEdge =
          cloud[x].slice == cloud[y].slice && (cloud[x].next == y || cloud[y].next == x);
      if (!contourEdge && !has(y, x)) addMissing(y, x, owner[t]);
    }

  std::vector<SlabHole> holes;
  std::vector<PointId> starts;
  for (const auto& [v, edges] : out) starts.push_back(v);
  std::sort(starts.begin(), starts.end());  // deterministic output
  for (PointId s : starts)
    for (std::size_t first = 0; first < out[s].size(); ++first) {
      if (out[s][first].used) continue;
      SlabHole hole;
      out[s][first].used = true;
      PointId from = s, at = out[s][first].to;
      if (out[s][first].owner >= 0) hole.patches.push_back(out[s][first].owner);
      hole.loop.push_back(s);
      const std::size_t guard = 4 * cloud.size() + 8;
      while (hole.loop.size() < guard) {
        // The next half-edge out of `at`: the one whose target comes last before `from` in the
        // rotation; the start half-edge closes the loop.
        const bool lower = cloud[at].slice == lowerSlice;
        const double kFrom = rotationKey(cloud, at, from, lower);
        auto& cand = out[at];
        int below = -1, any = -1;
        double belowKey = 0.0, anyKey = 0.0;
        for (std::size_t i = 0; i < cand.size(); ++i) {
          if (cand[i].used && !(at == s && i == first)) continue;
          const double k = rotationKey(cloud, at, cand[i].to, lower);
          if (k < kFrom && (below < 0 || k > belowKey)) {
            below = static_cast<int>(i);
            belowKey = k;
          }
          if (any < 0 || k > anyKey) {
            any = static_cast<int>(i);
            anyKey = k;
          }
        }
        const int best = below >= 0 ? below : any;
        if (best < 0) break;
        if (at == s && static_cast<std::size_t>(best) == first) {
          hole.closed = true;
          break;
        }
        OutEdge& e = cand[static_cast<std::size_t>(best)];
        e.used = true;
        if (e.owner >= 0) hole.patches.push_back(e.owner);
        hole.loop.push_back(at);
        from = at;
        at = e.to;
      }
      std::sort(hole.patches.begin(), hole.patches.end());
      hole.patches.erase(std::unique(hole.patches.begin(), hole.patches.end()), hole.patches.end());
      holes.push_back(std::move(hole));
    }
  return holes;
}

}  // namespace fm
