#include "core/mesh/Validate.h"

#include "core/mesh/EdgeTable.h"
#include "core/mesh/MeshConversion.h"
#include "core/mesh/SelfIntersection.h"

#include <tbb/task_group.h>
#include <Eigen/Geometry>
#include <algorithm>
#include <bit>
#include <numeric>
#include <tuple>
#include <utility>

namespace fm {
namespace {

class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  std::size_t find(std::size_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(std::size_t a, std::size_t b) { parent_[find(a)] = find(b); }

 private:
  std::vector<std::size_t> parent_;
};

}  // namespace

EdgeCounts countEdges(const EdgeTable& table) {
  EdgeCounts c;
  for (std::size_t g = 0; g < table.edgeCount(); ++g) {
    const auto uses = table.edge(g);
    if (uses.size() == 1) ++c.boundary;
    if (uses.size() > 2) ++c.nonManifold;
    if (uses.size() == 2 && uses[0].forward == uses[1].forward) ++c.inconsistent;
  }
  return c;
}

namespace {

std::size_t componentsOf(std::size_t triangleCount, const EdgeTable& table) {
  const std::vector<std::size_t> label = componentLabels(triangleCount, table);
  return label.empty() ? 0 : *std::max_element(label.begin(), label.end()) + 1;
}

// The ids the triangles use, ascending, each once. Dense ids (the usual case: a fragment's
// points) are marked in one pass; sparse ones are sorted.
std::vector<PointId> usedIds(std::span<const Triangle> triangles) {
  const PointId maxId = maxPointId(triangles);
  std::vector<PointId> ids;
  if (idsAreDense(triangles, maxId)) {
    std::vector<char> used(triangles.empty() ? 0 : std::size_t{maxId} + 1, 0);
    for (const Triangle& t : triangles)
      for (PointId v : t) used[v] = 1;
    for (std::size_t v = 0; v < used.size(); ++v)
      if (used[v]) ids.push_back(static_cast<PointId>(v));
    return ids;
  }
  ids.reserve(triangles.size() * 3);
  for (const Triangle& t : triangles) ids.insert(ids.end(), t.begin(), t.end());
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

std::size_t usedVertexCount(std::span<const Triangle> triangles) {
  return usedIds(triangles).size();
}

// V - E + F, with V the used vertices counted by the caller.
long eulerOf(std::size_t vertices, std::span<const Triangle> triangles, const EdgeTable& table) {
  return static_cast<long>(vertices) - static_cast<long>(table.edgeCount()) +
         static_cast<long>(triangles.size());
}

Vec3 centroidOfUsed(std::span<const Vec3> positions, std::span<const Triangle> triangles);

// Components whose own signed volume is not positive (triangles with an id out of range are
// left out of the sums).
std::size_t countInvertedComponents(std::span<const Vec3> positions,
                                    std::span<const Triangle> triangles,
                                    const std::vector<std::size_t>& label, std::size_t components) {
  std::vector<Triangle> inRange;
  std::vector<std::size_t> inRangeLabel;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const Triangle& tri = triangles[t];
    if (tri[0] < positions.size() && tri[1] < positions.size() && tri[2] < positions.size()) {
      inRange.push_back(tri);
      inRangeLabel.push_back(label[t]);
    }
  }
  const Vec3 o = centroidOfUsed(positions, inRange);
  std::vector<long double> volume(components, 0);
  for (std::size_t t = 0; t < inRange.size(); ++t) {
    const Vec3 a = positions[inRange[t][0]] - o, b = positions[inRange[t][1]] - o,
               c = positions[inRange[t][2]] - o;
    volume[inRangeLabel[t]] += static_cast<long double>(a.dot(b.cross(c)));
  }
  return static_cast<std::size_t>(
      std::count_if(volume.begin(), volume.end(), [](long double v) { return !(v > 0); }));
}

Vec3 centroidOfUsed(std::span<const Vec3> positions, std::span<const Triangle> triangles) {
  Vec3 sum = Vec3::Zero();
  for (const Triangle& t : triangles) sum += positions[t[0]] + positions[t[1]] + positions[t[2]];
  return triangles.empty() ? sum : Vec3(sum / (3.0 * static_cast<double>(triangles.size())));
}

}  // namespace

std::vector<std::size_t> componentLabels(std::size_t triangleCount, const EdgeTable& table) {
  UnionFind uf(triangleCount);
  for (std::size_t g = 0; g < table.edgeCount(); ++g) {
    const auto uses = table.edge(g);
    for (std::size_t k = 1; k < uses.size(); ++k) uf.unite(uses[0].triangle, uses[k].triangle);
  }
  std::vector<std::size_t> label(triangleCount), labelOfRoot(triangleCount, triangleCount);
  std::size_t next = 0;
  for (std::size_t t = 0; t < triangleCount; ++t) {
    std::size_t& l = labelOfRoot[uf.find(t)];
    if (l == triangleCount) l = next++;
    label[t] = l;
  }
  return label;
}

std::size_t countBoundaryEdges(std::span<const Triangle> triangles) {
  return countEdges(buildEdgeTable(triangles)).boundary;
}

std::size_t countNonManifoldEdges(std::span<const Triangle> triangles) {
  return countEdges(buildEdgeTable(triangles)).nonManifold;
}

std::size_t countInconsistentEdges(std::span<const Triangle> triangles) {
  return countEdges(buildEdgeTable(triangles)).inconsistent;
}

std::vector<PointId> nonManifoldVertices(std::span<const Triangle> triangles) {
  // Corner 3t + k is triangle t seen from its vertex t[k]; corners of one vertex are united when
  // their triangles share an edge at that vertex, so each fan becomes one set.
  // The spokes (other end of an edge at the vertex, corner) are bucketed by vertex, then each
  // vertex's few spokes sorted by their other end: equal neighbours are one edge's two sides.
  struct Spoke {
    PointId other;
    std::uint32_t corner;
  };
  const PointId maxId = maxPointId(triangles);
  if (!idsAreDense(triangles, maxId)) {  // sparse ids: bucket their ranks instead
    const DenseTriangles dense = withDenseIds(triangles);
    std::vector<PointId> pinched = nonManifoldVertices(dense.triangles);
    for (PointId& v : pinched) v = dense.ids[v];
    return pinched;
  }
  std::vector<std::uint32_t> start(triangles.empty() ? 1 : std::size_t{maxId} + 2, 0);
  auto usable = [](const Triangle& tri) {
    return tri[0] != tri[1] && tri[1] != tri[2] && tri[0] != tri[2];
  };
  for (const Triangle& tri : triangles)
    if (usable(tri))
      for (PointId v : tri) start[v + 1] += 2;
  for (std::size_t v = 1; v < start.size(); ++v) start[v] += start[v - 1];
  std::vector<Spoke> spokes(start.back());
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t t = 0; t < triangles.size(); ++t) {
      const Triangle& tri = triangles[t];
      if (!usable(tri)) continue;
      for (int k = 0; k < 3; ++k) {
        const auto corner = static_cast<std::uint32_t>(3 * t + k);
        spokes[fill[tri[k]]++] = {tri[(k + 1) % 3], corner};
        spokes[fill[tri[k]]++] = {tri[(k + 2) % 3], corner};
      }
    }
  }
  UnionFind uf(triangles.size() * 3);
  std::vector<PointId> pinched;
  for (std::size_t v = 0; v + 1 < start.size(); ++v) {
    const auto begin = spokes.begin() + start[v], end = spokes.begin() + start[v + 1];
    if (begin == end) continue;
    std::sort(begin, end, [](const Spoke& a, const Spoke& b) { return a.other < b.other; });
    for (auto it = begin + 1; it < end; ++it)
      if (it->other == (it - 1)->other) uf.unite(it->corner, (it - 1)->corner);
    const std::size_t root = uf.find(begin->corner);
    bool oneFan = true;
    for (auto it = begin; it < end && oneFan; ++it) oneFan = uf.find(it->corner) == root;
    if (!oneFan) pinched.push_back(static_cast<PointId>(v));
  }
  return pinched;
}

std::size_t countNonManifoldVertices(std::span<const Triangle> triangles) {
  return nonManifoldVertices(triangles).size();
}

std::size_t countDegenerateTriangles(std::span<const Vec3> positions,
                                     std::span<const Triangle> triangles) {
  return static_cast<std::size_t>(
      std::count_if(triangles.begin(), triangles.end(),
                    [&](const Triangle& t) { return isDegenerate(positions, t); }));
}

std::size_t countDuplicateTriangles(std::span<const Triangle> triangles) {
  return countDuplicateTriangles(triangles, buildEdgeTable(triangles));
}

std::size_t countDuplicateTriangles(std::span<const Triangle> triangles, const EdgeTable& table) {
  // Copies of a triangle share its edges, so they meet among each edge's uses: a triangle is a
  // copy when an earlier one there has its corners. An edge's uses are sorted by corners when
  // there are more than two (a non-manifold edge, or many copies), so no edge costs more than
  // its sort. A triangle of one point repeated has no edge; those are sorted apart (there are
  // none on a sewn surface).
  auto corners = [&](std::uint32_t t) {
    Triangle c = triangles[t];
    std::sort(c.begin(), c.end());
    return c;
  };
  std::vector<char> copy(triangles.size(), 0);
  std::vector<std::pair<Triangle, std::uint32_t>> group;
  for (std::size_t g = 0; g < table.edgeCount(); ++g) {
    const std::span<const EdgeUse> uses = table.edge(g);
    if (uses.size() == 2) {
      const std::uint32_t a = uses[0].triangle, b = uses[1].triangle;
      if (a != b && corners(a) == corners(b)) copy[std::max(a, b)] = 1;
      continue;
    }
    if (uses.size() < 2) continue;
    group.clear();
    for (const EdgeUse& u : uses) group.emplace_back(corners(u.triangle), u.triangle);
    std::sort(group.begin(), group.end());
    // In each run of equal corners the first triangle is the original (a triangle with a
    // repeated corner is in its run twice).
    for (std::size_t i = 1, first = 0; i < group.size(); ++i) {
      if (group[i].first != group[first].first) first = i;
      if (group[i].second != group[first].second) copy[group[i].second] = 1;
    }
  }
  std::vector<PointId> points;
  for (const Triangle& t : triangles)
    if (t[0] == t[1] && t[1] == t[2]) points.push_back(t[0]);
  std::sort(points.begin(), points.end());
  return static_cast<std::size_t>(std::count(copy.begin(), copy.end(), 1)) + points.size() -
         static_cast<std::size_t>(std::unique(points.begin(), points.end()) - points.begin());
}

std::size_t countComponents(std::span<const Triangle> triangles) {
  return componentsOf(triangles.size(), buildEdgeTable(triangles));
}

long eulerCharacteristic(std::span<const Triangle> triangles) {
  return eulerOf(usedVertexCount(triangles), triangles, buildEdgeTable(triangles));
}

double signedVolume(std::span<const Vec3> positions, std::span<const Triangle> triangles) {
  // Tetrahedra from a point near the surface instead of the origin: CT coordinates are far from
  // the origin, and the cancelling terms would otherwise lose digits.
  const Vec3 o = centroidOfUsed(positions, triangles);
  long double sum = 0;
  for (const Triangle& t : triangles) {
    const Vec3 a = positions[t[0]] - o, b = positions[t[1]] - o, c = positions[t[2]] - o;
    sum += static_cast<long double>(a.dot(b.cross(c)));
  }
  return static_cast<double>(sum / 6);
}

double surfaceArea(std::span<const Vec3> positions, std::span<const Triangle> triangles) {
  long double sum = 0;
  for (const Triangle& t : triangles) {
    const Vec3 &a = positions[t[0]], &b = positions[t[1]], &c = positions[t[2]];
    sum += static_cast<long double>((b - a).cross(c - a).norm());
  }
  return static_cast<double>(sum / 2);
}

std::size_t countSelfIntersections(std::span<const Vec3> positions,
                                   std::span<const Triangle> triangles) {
  return selfIntersectingPairs(positions, triangles).size();
}

std::size_t countVerticesOffContours(const PointCloud& cloud, std::span<const Triangle> triangles) {
  std::vector<PointId> bad;
  for (const Triangle& t : triangles) {
    for (PointId id : t) {
      if (id >= cloud.size()) bad.push_back(id);
    }
  }
  std::sort(bad.begin(), bad.end());
  return static_cast<std::size_t>(std::unique(bad.begin(), bad.end()) - bad.begin());
}

std::size_t countVerticesOffContours(const PointCloud& cloud, const TriMesh& mesh) {
  if (!hasMeshProperty<OpenMesh::VertexHandle, PointId>(mesh, prop::kPointId)) {
    return mesh.n_vertices();
  }
  auto ids = viewProperty<OpenMesh::VertexHandle, PointId>(mesh, prop::kPointId);
  std::size_t count = 0;
  for (auto v : mesh.vertices()) {
    const PointId id = ids[v];
    count += id >= cloud.size() || toVec3(mesh.point(v)) != cloud[id].position;
  }
  return count;
}

std::size_t countCoincidentVertices(std::span<const Vec3> positions,
                                    std::span<const Triangle> triangles) {
  const std::vector<PointId> ids = usedIds(triangles);
  // Sorted by a hash of the exact coordinates (integer keys sort fast; equal positions have
  // equal keys), then each run of equal keys is sorted by position to count the repeats.
  const auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x + 0.0); };  // -0 is 0
  std::vector<std::pair<std::uint64_t, PointId>> keyed(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const Vec3& p = positions[ids[i]];
    std::uint64_t h = bits(p.x()) * 0x9e3779b97f4a7c15ULL;
    h = (h ^ (h >> 29) ^ bits(p.y())) * 0xbf58476d1ce4e5b9ULL;
    h = (h ^ (h >> 31) ^ bits(p.z())) * 0x94d049bb133111ebULL;
    keyed[i] = {h ^ (h >> 32), ids[i]};
  }
  std::sort(keyed.begin(), keyed.end());
  const auto byPosition = [&](const auto& a, const auto& b) {
    const Vec3 &p = positions[a.second], &q = positions[b.second];
    return std::tie(p.x(), p.y(), p.z()) < std::tie(q.x(), q.y(), q.z());
  };
  std::size_t count = 0;
  for (std::size_t i = 0, j = 0; i < keyed.size(); i = j) {
    for (j = i + 1; j < keyed.size() && keyed[j].first == keyed[i].first;) ++j;
    if (j - i < 2) continue;
    std::sort(keyed.begin() + i, keyed.begin() + j, byPosition);
    for (std::size_t k = i + 1; k < j; ++k)
      count += positions[keyed[k].second] == positions[keyed[k - 1].second];
  }
  return count;
}

MeshReport validate(std::span<const Vec3> positions, const TriangleSoup& soup,
                    const ValidateOptions& options, CrossingMemo* crossings) {
  MeshReport r;
  r.triangles = soup.triangles.size();
  r.vertices = usedVertexCount(soup.triangles);
  // Triangles naming a missing vertex have no geometry; topology is still counted on all.
  std::vector<Triangle> inRange;
  inRange.reserve(soup.triangles.size());
  std::vector<PointId> badIds;
  for (const Triangle& t : soup.triangles) {
    bool ok = true;
    for (PointId id : t) {
      if (id >= positions.size()) {
        ok = false;
        badIds.push_back(id);
      }
    }
    if (ok) inRange.push_back(t);
  }
  std::sort(badIds.begin(), badIds.end());
  r.verticesOffContours =
      static_cast<std::size_t>(std::unique(badIds.begin(), badIds.end()) - badIds.begin());

  // The crossing search (the costliest check) as a task beside the rest, which it shares no
  // state with.
  tbb::task_group search;
  if (options.selfIntersections) {
    search.run([&] {
      r.selfIntersections = crossings ? crossings->update(positions, inRange).size()
                                      : countSelfIntersections(positions, inRange);
    });
    r.selfIntersectionsChecked = true;
  }
  const EdgeTable table = buildEdgeTable(soup.triangles);
  const EdgeCounts edges = countEdges(table);
  r.boundaryEdges = edges.boundary;
  r.nonManifoldEdges = edges.nonManifold;
  r.inconsistentEdges = edges.inconsistent;
  r.nonManifoldVertices = countNonManifoldVertices(soup.triangles);
  r.duplicates = countDuplicateTriangles(soup.triangles, table);
  const std::vector<std::size_t> label = componentLabels(soup.triangles.size(), table);
  r.components = label.empty() ? 0 : *std::max_element(label.begin(), label.end()) + 1;
  r.invertedComponents = countInvertedComponents(positions, soup.triangles, label, r.components);
  r.euler = eulerOf(r.vertices, soup.triangles, table);
  r.degenerate = countDegenerateTriangles(positions, inRange);
  r.volumeMm3 = signedVolume(positions, inRange);
  r.areaMm2 = surfaceArea(positions, inRange);
  r.coincidentVertices = countCoincidentVertices(positions, inRange);
  search.wait();
  r.closed = r.triangles > 0 && r.boundaryEdges == 0;
  r.manifold = r.nonManifoldEdges == 0 && r.nonManifoldVertices == 0;
  r.outward = r.closed && r.manifold && r.inconsistentEdges == 0 && r.invertedComponents == 0 &&
              r.volumeMm3 > 0;
  return r;
}

MeshReport validate(const PointCloud& cloud, const TriangleSoup& soup,
                    const ValidateOptions& options, CrossingMemo* crossings) {
  return validate(positionsOf(cloud), soup, options, crossings);
}

MeshReport validate(const PointCloud& cloud, const TriMesh& mesh, const ValidateOptions& options) {
  const MeshArrays arrays = fromOpenMesh(mesh);
  MeshReport r = validate(arrays.positions, arrays.soup, options);
  r.verticesOffContours = countVerticesOffContours(cloud, mesh);
  return r;
}

}  // namespace fm
