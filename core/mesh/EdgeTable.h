#pragma once
/// @file EdgeTable.h
/// The undirected edges of a triangle soup with every use of each, the shared input of the
/// topological validators and of the soup-to-OpenMesh conversion.
#include "core/mesh/TriangleSoup.h"

#include <cstdint>
#include <span>
#include <vector>

namespace fm {

/// One triangle's use of an edge {lo, hi} (lo < hi).
struct EdgeUse {
  PointId lo = 0, hi = 0;
  std::uint32_t triangle = 0;  ///< index in the soup
  bool forward = false;        ///< the triangle runs lo -> hi (false: hi -> lo)
};

/// Edge uses grouped by edge: group g is uses[start[g], start[g + 1]).
struct EdgeTable {
  std::vector<EdgeUse> uses;
  std::vector<std::size_t> start{0};

  std::size_t edgeCount() const { return start.size() - 1; }
  std::span<const EdgeUse> edge(std::size_t g) const {
    return std::span<const EdgeUse>(uses).subspan(start[g], start[g + 1] - start[g]);
  }
};

/// Builds the table. A triangle side whose two ends are the same index is no edge and is left
/// out; such triangles are counted as degenerate.
EdgeTable buildEdgeTable(std::span<const Triangle> triangles);

}  // namespace fm
