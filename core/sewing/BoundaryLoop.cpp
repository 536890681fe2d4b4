#include "core/sewing/BoundaryLoop.h"

#include "core/mesh/EdgeTable.h"

#include <algorithm>
#include <map>
#include <set>
#include <unordered_map>

namespace fm {

namespace {

/// The boundary half-edges of @p tris in the edge table's order (boundaryLoop's walk starts from
/// it, so re-fills are the same from run to run).
std::vector<std::pair<PointId, PointId>> unsortedBoundaryHalfEdges(std::span<const Triangle> tris) {
  const EdgeTable table = buildEdgeTable(tris);
  std::vector<std::pair<PointId, PointId>> edges;
  for (std::size_t g = 0; g < table.edgeCount(); ++g)
    if (const auto uses = table.edge(g); uses.size() == 1)
      edges.push_back(uses[0].forward ? std::pair{uses[0].lo, uses[0].hi}
                                      : std::pair{uses[0].hi, uses[0].lo});
  return edges;
}

}  // namespace

std::vector<std::pair<PointId, PointId>> boundaryHalfEdges(std::span<const Triangle> tris) {
  std::vector<std::pair<PointId, PointId>> edges = unsortedBoundaryHalfEdges(tris);
  std::sort(edges.begin(), edges.end());
  return edges;
}

std::optional<PinchedLoops> pinchedBoundaryLoops(std::span<const Triangle> tris) {
  const std::vector<std::pair<PointId, PointId>> edges = unsortedBoundaryHalfEdges(tris);
  if (edges.empty()) return std::nullopt;
  // Each half-edge's triangle, to turn round a point from a fan's way in to its way out.
  std::map<std::pair<PointId, PointId>, std::size_t> owner;
  for (std::size_t t = 0; t < tris.size(); ++t)
    for (int k = 0; k < 3; ++k)
      if (!owner.emplace(std::pair{tris[t][k], tris[t][(k + 1) % 3]}, t).second)
        return std::nullopt;  // a half-edge twice: no surface to walk
  std::map<PointId, std::size_t> outs;
  for (const auto& e : edges) ++outs[e.first];
  PinchedLoops out;
  for (const auto& [v, n] : outs) {
    out.extraFans += n - 1;
    if (n > 1) out.pinches.push_back(v);  // std::map: in order
  }
  // The way out of the fan that @p in (u -> v) enters: round v through the triangles, each
  // (x, v, y) entered by x -> v and left by v -> y, until v -> y has no triangle beyond it.
  auto wayOut = [&](const std::pair<PointId, PointId>& in) -> std::optional<PointId> {
    const PointId v = in.second;
    std::pair<PointId, PointId> at = in;
    for (std::size_t turns = 0; turns <= tris.size(); ++turns) {
      const Triangle& t = tris[owner.at(at)];
      const int i = t[0] == v ? 0 : t[1] == v ? 1 : 2;
      const PointId y = t[(i + 1) % 3];
      if (!owner.count({y, v})) return y;  // v -> y is on the boundary
      at = {y, v};
    }
    return std::nullopt;
  };
  // Walked from each half-edge in the edge table's order, so the loops come out the same from
  // run to run.
  std::set<std::pair<PointId, PointId>> walked;
  for (const auto& first : edges) {
    if (walked.count(first)) continue;
    std::vector<PointId> loop;
    std::pair<PointId, PointId> e = first;
    do {
      if (!walked.insert(e).second) return std::nullopt;
      loop.push_back(e.first);
      const std::optional<PointId> next = wayOut(e);
      if (!next) return std::nullopt;
      e = {e.second, *next};
    } while (e != first);
    out.loops.push_back(std::move(loop));
  }
  return out;
}

std::optional<std::vector<std::vector<PointId>>> boundaryLoops(std::span<const Triangle> tris) {
  std::optional<PinchedLoops> cut = pinchedBoundaryLoops(tris);
  if (!cut || cut->extraFans > 0) return std::nullopt;
  return std::move(cut->loops);
}

std::optional<std::vector<PointId>> boundaryLoop(std::span<const Triangle> tris) {
  std::unordered_map<PointId, PointId> next;
  for (const auto& [from, to] : unsortedBoundaryHalfEdges(tris))
    if (!next.emplace(from, to).second) return std::nullopt;
  if (next.empty()) return std::nullopt;
  std::vector<PointId> loop{next.begin()->first};
  for (;;) {
    const auto it = next.find(loop.back());
    if (it == next.end()) return std::nullopt;
    if (it->second == loop.front()) break;
    if (loop.size() == next.size()) return std::nullopt;
    loop.push_back(it->second);
  }
  if (loop.size() != next.size()) return std::nullopt;
  return loop;
}

bool loopRuns(std::span<const PointId> loop, std::span<const std::pair<PointId, PointId>> edges) {
  std::set<std::pair<PointId, PointId>> own;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const PointId a = loop[i], b = loop[(i + 1) % loop.size()];
    if (!own.erase({b, a})) own.emplace(a, b);
  }
  return std::equal(own.begin(), own.end(), edges.begin(), edges.end());
}

}  // namespace fm
