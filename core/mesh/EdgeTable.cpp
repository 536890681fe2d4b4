#include "core/mesh/EdgeTable.h"

#include <algorithm>
#include <tuple>

namespace fm {

EdgeTable buildEdgeTable(std::span<const Triangle> triangles) {
  EdgeTable table;
  table.uses.reserve(triangles.size() * 3);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const PointId a = triangles[t][k], b = triangles[t][(k + 1) % 3];
      if (a == b) continue;
      table.uses.push_back({std::min(a, b), std::max(a, b), static_cast<std::uint32_t>(t), a < b});
    }
  }
  std::sort(table.uses.begin(), table.uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
    return std::tie(x.lo, x.hi, x.triangle) < std::tie(y.lo, y.hi, y.triangle);
  });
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
