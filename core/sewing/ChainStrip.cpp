#include "core/sewing/ChainStrip.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <utility>

namespace fm {
namespace {

double area(const PointCloud& cloud, PointId a, PointId b, PointId c) {
  return 0.5 * (cloud[b].position - cloud[a].position)
                   .cross(cloud[c].position - cloud[a].position)
                   .norm();
}

/// The paper's greedy rule: advance on the shorter new rung.
std::vector<Triangle> greedy(const PointCloud& cloud, std::span<const PointId> lower,
                             std::span<const PointId> upper) {
  std::vector<Triangle> out;
  std::size_t i = 0, j = 0;
  const std::size_t n = lower.size() - 1, m = upper.size() - 1;
  while (i < n || j < m) {
    bool advanceLower = j == m;
    if (i < n && j < m) {
      const double dA = (cloud[lower[i]].position - cloud[upper[j + 1]].position).squaredNorm();
      const double dB = (cloud[upper[j]].position - cloud[lower[i + 1]].position).squaredNorm();
      advanceLower = dB <= dA;
    }
    if (advanceLower) {
      out.push_back({lower[i], lower[i + 1], upper[j]});
      ++i;
    } else {
      out.push_back({upper[j + 1], upper[j], lower[i]});
      ++j;
    }
  }
  return out;
}

// The optimal tiling under area plus @p extraCost (null: area only), by dynamic programming
// over the (lower, upper) rung grid.
std::optional<std::vector<Triangle>> leastCostTiling(
    const PointCloud& cloud, std::span<const PointId> lower, std::span<const PointId> upper,
    const std::function<bool(PointId, PointId)>& edgeExists,
    const std::function<double(const Triangle&)>& extraCost) {
  const std::size_t n = lower.size() - 1, m = upper.size() - 1;
  // cost[i][j]: least area tiling from (0, 0) to rung (i, j); from[i][j]: 1 came by advancing
  // the lower chain, 2 the upper one.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const std::size_t w = m + 1;
  std::vector<double> cost((n + 1) * w, kInf);
  std::vector<std::uint8_t> from((n + 1) * w, 0);
  cost[0] = 0.0;
  auto blocked = [&](std::size_t i, std::size_t j) {
    if (i == n && j == m) return false;  // the end rung is the gap's own boundary
    return edgeExists && edgeExists(lower[i], upper[j]);
  };
  for (std::size_t i = 0; i <= n; ++i)
    for (std::size_t j = 0; j <= m; ++j) {
      const double here = cost[i * w + j];
      if (here == kInf) continue;
      if (i < n && !blocked(i + 1, j)) {
        const Triangle t{lower[i], lower[i + 1], upper[j]};
        const double c = here + area(cloud, t[0], t[1], t[2]) + (extraCost ? extraCost(t) : 0.0);
        if (c < cost[(i + 1) * w + j]) {
          cost[(i + 1) * w + j] = c;
          from[(i + 1) * w + j] = 1;
        }
      }
      if (j < m && !blocked(i, j + 1)) {
        const Triangle t{upper[j + 1], upper[j], lower[i]};
        const double c = here + area(cloud, t[0], t[1], t[2]) + (extraCost ? extraCost(t) : 0.0);
        if (c < cost[i * w + j + 1]) {
          cost[i * w + j + 1] = c;
          from[i * w + j + 1] = 2;
        }
      }
    }
  if (cost[n * w + m] == kInf) return std::nullopt;
  std::vector<Triangle> out;
  out.reserve(n + m);
  for (std::size_t i = n, j = m; i + j > 0;) {
    if (from[i * w + j] == 1) {
      out.push_back({lower[i - 1], lower[i], upper[j]});
      --i;
    } else {
      out.push_back({upper[j], upper[j - 1], lower[i]});
      --j;
    }
  }
  return std::vector<Triangle>(out.rbegin(), out.rend());
}

// A directed edge two triangles of @p tiles both use, if any.
std::optional<std::pair<PointId, PointId>> repeatedHalfEdge(const std::vector<Triangle>& tiles) {
  std::vector<std::pair<PointId, PointId>> halfEdges;
  halfEdges.reserve(3 * tiles.size());
  for (const Triangle& t : tiles)
    for (int e = 0; e < 3; ++e) halfEdges.emplace_back(t[e], t[(e + 1) % 3]);
  std::sort(halfEdges.begin(), halfEdges.end());
  const auto twice = std::adjacent_find(halfEdges.begin(), halfEdges.end());
  if (twice == halfEdges.end()) return std::nullopt;
  return *twice;
}

// Whether @p chain passes one point twice (a keyhole's ends, a closed contour's first point).
bool repeatsAPoint(std::span<const PointId> chain) {
  std::vector<PointId> sorted(chain.begin(), chain.end());
  std::sort(sorted.begin(), sorted.end());
  return std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
}

}  // namespace

std::optional<std::vector<Triangle>> tileChains(
    const PointCloud& cloud, std::span<const PointId> lower, std::span<const PointId> upper,
    const std::function<bool(PointId, PointId)>& edgeExists, std::size_t maxOptimalCells,
    const std::function<double(const Triangle&)>& extraCost) {
  const std::size_t n = lower.size() - 1, m = upper.size() - 1;
  if (lower.empty() || upper.empty() || n + m == 0) return std::nullopt;
  if ((n + 1) * (m + 1) > maxOptimalCells) return greedy(cloud, lower, upper);
  // The least-area tiling first, with the extra cost asked only of its own n + m triangles:
  // when all are free it is the least-cost tiling too, exactly as the full search would find
  // it. (Extra costs are >= 0, so every cell's cost is at least its area-only cost, by
  // monotone rounding; along the area-only path the costs are equal and every comparison
  // there resolves as before, ties included, since the lower-chain predecessor is met first
  // in both.) The full search asks about all 2 n m candidates, each a crossing test against
  // the slab; most holes need none of them.
  //
  // A chain that passes one point twice (a whole contour keyholed into the hole, a ring of two
  // such contours) has two rungs per partner point that are one edge: a tiling that stays on
  // one partner from the first pass to the second (a fan over the whole contour) uses that edge
  // twice in each direction. Such a rung is avoided altogether and the tiling found again. (A
  // chain edge used twice is no rung to avoid: that tiling is returned, for the caller's
  // half-edge check to refuse.) Chains without a repeated point have no such rung: their
  // tilings are not checked.
  const bool passesAPointTwice = repeatsAPoint(lower) || repeatsAPoint(upper);
  std::vector<std::pair<PointId, PointId>> avoided;
  const std::function<bool(PointId, PointId)> existsOrAvoided = [&](PointId a, PointId b) {
    const std::pair<PointId, PointId> rung{std::min(a, b), std::max(a, b)};
    return std::find(avoided.begin(), avoided.end(), rung) != avoided.end() ||
           (edgeExists && edgeExists(a, b));
  };
  auto tile = [&](const std::function<double(const Triangle&)>& cost) {
    if (!passesAPointTwice) return leastCostTiling(cloud, lower, upper, edgeExists, cost);
    for (int attempt = 0; attempt < 8; ++attempt) {
      std::optional<std::vector<Triangle>> tiles =
          leastCostTiling(cloud, lower, upper, existsOrAvoided, cost);
      if (!tiles) return tiles;
      const std::optional<std::pair<PointId, PointId>> twice = repeatedHalfEdge(*tiles);
      if (!twice || cloud[twice->first].slice == cloud[twice->second].slice) return tiles;
      avoided.emplace_back(std::min(twice->first, twice->second),
                           std::max(twice->first, twice->second));
    }
    return std::optional<std::vector<Triangle>>{};
  };
  std::optional<std::vector<Triangle>> tiles = tile(nullptr);
  if (!tiles || !extraCost) return tiles;  // blocked for area alone is blocked for any cost
  if (std::all_of(tiles->begin(), tiles->end(),
                  [&](const Triangle& t) { return extraCost(t) == 0.0; }))
    return tiles;
  return tile(extraCost);
}

}  // namespace fm
