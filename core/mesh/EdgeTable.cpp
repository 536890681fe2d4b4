#include "core/mesh/EdgeTable.h"

#include <algorithm>
#include <optional>
#include <tuple>

namespace fm {

EdgeTable buildEdgeTable(std::span<const Triangle> triangles) {
  EdgeTable table;
  auto use = [&](std::size_t t, int k) -> std::optional<EdgeUse> {
    const PointId a = triangles[t][k], b = triangles[t][(k + 1) % 3];
    if (a == b) return std::nullopt;
    return EdgeUse{std::min(a, b), std::max(a, b), static_cast<std::uint32_t>(t), a < b};
  };
  const PointId maxId = maxPointId(triangles);
  if (!idsAreDense(triangles, maxId)) {  // sparse ids: one comparison sort
    table.uses.reserve(triangles.size() * 3);
    for (std::size_t t = 0; t < triangles.size(); ++t)
      for (int k = 0; k < 3; ++k)
        if (const auto u = use(t, k)) table.uses.push_back(*u);
    std::sort(table.uses.begin(), table.uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
      return std::tie(x.lo, x.hi, x.triangle) < std::tie(y.lo, y.hi, y.triangle);
    });
  } else {
    // Dense ids: the uses are bucketed by their lower end in triangle order (a counting sort,
    // linear), then each bucket, a vertex's few edges, is ordered by the upper end, stably so
    // that the triangles stay in order. Same order as the comparison sort, a third of its time
    // on a million triangles; every validator and the sewing build this table.
    std::vector<std::uint32_t> begin(std::size_t{maxId} + 2, 0);
    for (std::size_t t = 0; t < triangles.size(); ++t)
      for (int k = 0; k < 3; ++k)
        if (const auto u = use(t, k)) ++begin[u->lo + 1];
    for (std::size_t v = 1; v < begin.size(); ++v) begin[v] += begin[v - 1];
    table.uses.resize(begin.back());
    std::vector<std::uint32_t> fill(begin.begin(), begin.end() - 1);
    for (std::size_t t = 0; t < triangles.size(); ++t)
      for (int k = 0; k < 3; ++k)
        if (const auto u = use(t, k)) table.uses[fill[u->lo]++] = *u;
    const auto byUpper = [](const EdgeUse& x, const EdgeUse& y) { return x.hi < y.hi; };
    for (std::size_t v = 0; v + 1 < begin.size(); ++v) {
      const auto first = table.uses.begin() + begin[v], last = table.uses.begin() + begin[v + 1];
      if (last - first < 2) continue;
      if (last - first <= 16) {
        for (auto it = first + 1; it < last; ++it)  // insertion sort: stable, fast when tiny
          for (auto jt = it; jt > first && byUpper(*jt, *(jt - 1)); --jt)
            std::iter_swap(jt, jt - 1);
      } else {
        std::stable_sort(first, last, byUpper);
      }
    }
  }
  for (std::size_t i = 1; i <= table.uses.size(); ++i) {
    if (i == table.uses.size() || table.uses[i].lo != table.uses[i - 1].lo ||
        table.uses[i].hi != table.uses[i - 1].hi) {
      table.start.push_back(i);
    }
  }
  if (table.uses.empty()) table.start.assign(1, 0);
  return table;
}

}  // namespace fm
