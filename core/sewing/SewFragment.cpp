#include "core/sewing/SewFragment.h"

#include "core/geometry/Error.h"
#include "core/geometry/InclusionTest.h"
#include "core/mesh/EdgeTable.h"
#include "core/mesh/Predicates.h"
#include "core/mesh/SelfIntersection.h"
#include "core/mesh/TriangleIntersection.h"
#include "core/mesh/Validate.h"
#include "core/sewing/BoundaryLoop.h"
#include "core/sewing/ChainStrip.h"
#include "core/sewing/EarClipping.h"
#include "core/sewing/HalfEdgeGuard.h"
#include "core/sewing/MinAreaTriangulation.h"
#include "core/sewing/SlabHoles.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>
#include <Eigen/Geometry>
#include <boost/container_hash/hash.hpp>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <numeric>
#include <optional>
#include <ranges>
#include <set>
#include <span>
#include <string>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

namespace fm {
namespace {

/// The frame maps index space to mm with a reflection: patch triangles were flipped to face out
/// in mm, so they are flipped back to work in index space, where contour order fixes every
/// orientation, and the result is flipped once at the end.
bool isMirrored(const GridFrame& frame) {
  const Eigen::Matrix3d m = frame.direction * frame.spacing.asDiagonal();
  return m.determinant() < 0.0;
}

Triangle flipped(Triangle t) {
  std::swap(t[1], t[2]);
  return t;
}

NodeId commonAncestor(const TetraTree& tree, NodeId a, NodeId b) {
  while (a != b) {
    if (tree.node(a).level >= tree.node(b).level)
      a = tree.node(a).parent;
    else
      b = tree.node(b).parent;
  }
  return a;
}

/// A fill to run at a tree node.
struct Job {
  SewKind kind = SewKind::Seam;
  NodeId node = kRootNode;
  double widthMm = 0.0;
  int slice = 0;              ///< lower slice of the pair; a cap's own slice
  std::vector<PointId> loop;  ///< the hole; a ring's two contours joined by a keyhole
  std::array<int, 2> patches{-1, -1};
};

/// The first position of @p loop whose slice is not its predecessor's (where a run of points on
/// one slice begins); loop.size() when the whole loop lies on one slice.
std::size_t runStart(const PointCloud& cloud, std::span<const PointId> loop) {
  const std::size_t n = loop.size();
  std::size_t start = 0;
  while (start < n && cloud[loop[start]].slice == cloud[loop[(start + n - 1) % n]].slice) ++start;
  return start;
}

/// The loop cut into maximal runs of points on one slice, starting at a run boundary.
std::vector<std::vector<PointId>> sliceRuns(const PointCloud& cloud,
                                            const std::vector<PointId>& loop) {
  const std::size_t n = loop.size();
  const std::size_t start = runStart(cloud, loop);
  if (start == n) return {loop};
  std::vector<std::vector<PointId>> runs;
  for (std::size_t i = 0; i < n; ++i) {
    const PointId v = loop[(start + i) % n];
    if (runs.empty() || cloud[runs.back().back()].slice != cloud[v].slice) runs.emplace_back();
    runs.back().push_back(v);
  }
  return runs;
}

/// The lowest and highest slice a triangle touches: (k, k + 1) for a slice-pair triangle, (k, k)
/// for a flat one (a cap).
std::pair<int, int> sliceRange(const PointCloud& cloud, const Triangle& t) {
  return {std::min({cloud[t[0]].slice, cloud[t[1]].slice, cloud[t[2]].slice}),
          std::max({cloud[t[0]].slice, cloud[t[1]].slice, cloud[t[2]].slice})};
}

double distanceMm(const PointCloud& cloud, PointId a, PointId b) {
  return (cloud[a].position - cloud[b].position).norm();
}

/// Whether edge a-b crosses the ray from @p p towards +x: one step of the crossing number.
bool crossesRay(const Vec2& a, const Vec2& b, const Vec2& p) {
  return (a.y() > p.y()) != (b.y() > p.y()) &&
         p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x();
}

/// Crossing-number point-in-polygon on grid coordinates.
bool insideGrid(const PointCloud& cloud, const Vec2& p, std::span<const PointId> polygon) {
  bool in = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++)
    if (crossesRay(cloud[polygon[i]].grid, cloud[polygon[j]].grid, p)) in = !in;
  return in;
}

/// Whether a vertex of one contour lies inside the other (on its boundary counted either way).
bool overlap(const PointCloud& cloud, const std::vector<PointId>& a,
             const std::vector<PointId>& b) {
  for (PointId v : a)
    if (insideGrid(cloud, cloud[v].grid, b)) return true;
  for (PointId v : b)
    if (insideGrid(cloud, cloud[v].grid, a)) return true;
  return false;
}

/// Twice the signed area of (a, b, c); exact on marching-squares points (half-integers).
double orient(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

/// Whether segment pq meets segment cd anywhere but at p or q themselves.
bool segmentsMeet(const Vec2& p, const Vec2& q, const Vec2& c, const Vec2& d) {
  const double o1 = orient(p, q, c), o2 = orient(p, q, d);
  const double o3 = orient(c, d, p), o4 = orient(c, d, q);
  if (((o1 < 0 && o2 > 0) || (o1 > 0 && o2 < 0)) && ((o3 < 0 && o4 > 0) || (o3 > 0 && o4 < 0)))
    return true;
  // An end of cd strictly inside pq (the chord grazes a contour vertex).
  auto within = [&](const Vec2& x) {
    return x != p && x != q && (x - p).dot(q - p) > 0 && (x - q).dot(p - q) > 0;
  };
  return (o1 == 0 && within(c)) || (o2 == 0 && within(d));
}

/// Whether segments ab and cd meet anywhere but at a shared end: segmentsMeet both ways, after a
/// bounding-box rejection.
bool segmentsCross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  if (std::max(a.x(), b.x()) < std::min(c.x(), d.x()) ||
      std::max(c.x(), d.x()) < std::min(a.x(), b.x()) ||
      std::max(a.y(), b.y()) < std::min(c.y(), d.y()) ||
      std::max(c.y(), d.y()) < std::min(a.y(), b.y()))
    return false;
  return segmentsMeet(a, b, c, d) || segmentsMeet(c, d, a, b);
}

/// Whether @p loop, dropped onto the slice plane (grid coordinates), is a simple polygon, or a
/// weakly simple one whose only contacts are revisits of one point (a keyhole's bridge walked
/// both ways): no two points at one place, no two edges meeting but at a shared point.
bool projectionSimple(const PointCloud& cloud, std::span<const PointId> loop) {
  const std::size_t n = loop.size();
  if (n < 3) return false;
  {
    std::vector<std::tuple<double, double, PointId>> sorted;
    sorted.reserve(n);
    for (PointId v : loop) sorted.emplace_back(cloud[v].grid.x(), cloud[v].grid.y(), v);
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t i = 1; i < n; ++i)
      if (std::get<0>(sorted[i]) == std::get<0>(sorted[i - 1]) &&
          std::get<1>(sorted[i]) == std::get<1>(sorted[i - 1]) &&
          std::get<2>(sorted[i]) != std::get<2>(sorted[i - 1]))
        return false;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const PointId u0 = loop[i], u1 = loop[(i + 1) % n];
    const Vec2 &a = cloud[u0].grid, &b = cloud[u1].grid;
    for (std::size_t j = i + 1; j < n; ++j) {
      const PointId w0 = loop[j], w1 = loop[(j + 1) % n];
      if (u0 == w0 || u0 == w1 || u1 == w0 || u1 == w1) continue;  // neighbours, revisits
      if (segmentsCross(a, b, cloud[w0].grid, cloud[w1].grid)) return false;
    }
  }
  return true;
}

/// Whether @p p is inside @p polygon and not on its boundary (exact on grid coordinates).
bool strictlyInsideGrid(const PointCloud& cloud, const Vec2& p, std::span<const PointId> polygon) {
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Vec2 &a = cloud[polygon[i]].grid, &b = cloud[polygon[j]].grid;
    if (orient(a, b, p) == 0 && (p - a).dot(p - b) <= 0) return false;
  }
  return insideGrid(cloud, p, polygon);
}

/// The centroid of @p t in grid coordinates (where the region tests look).
Vec2 gridCentroid(const PointCloud& cloud, const Triangle& t) {
  return (cloud[t[0]].grid + cloud[t[1]].grid + cloud[t[2]].grid) / 3.0;
}

/// A point strictly inside a contour: the centroid of its first ear.
std::optional<Vec2> interiorPoint(const PointCloud& cloud, std::span<const PointId> contour) {
  const auto ears = earClip(cloud, contour);
  if (!ears || ears->empty()) return std::nullopt;
  return gridCentroid(cloud, ears->front());
}

/// The box of @p loop's grid coordinates.
Eigen::AlignedBox2d gridBox(const PointCloud& cloud, std::span<const PointId> loop) {
  Eigen::AlignedBox2d box;
  for (PointId v : loop) box.extend(cloud[v].grid);
  return box;
}

/// Whether an edge of @p a and an edge of @p b cross at a point inside both (neither passing
/// through an end of the other). The regions of two simple polygons overlap round such a point
/// even when no corner of either lies inside the other: two bars crossing, which simplified
/// contours make of voxel runs (each side keeps its two ends only). Only the edges whose boxes
/// meet the other contour's box are paired.
bool edgesCrossProperly(const PointCloud& cloud, std::span<const PointId> a,
                        std::span<const PointId> b) {
  const auto edgesNear = [&](std::span<const PointId> loop, const Eigen::AlignedBox2d& box) {
    std::vector<std::pair<Vec2, Vec2>> edges;
    for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
      const Vec2 &p = cloud[loop[j]].grid, &q = cloud[loop[i]].grid;
      if (box.intersects(Eigen::AlignedBox2d(p.cwiseMin(q), p.cwiseMax(q))))
        edges.emplace_back(p, q);
    }
    return edges;
  };
  const auto ofA = edgesNear(a, gridBox(cloud, b)), ofB = edgesNear(b, gridBox(cloud, a));
  const auto opposite = [](double x, double y) { return (x < 0 && y > 0) || (x > 0 && y < 0); };
  for (const auto& [p, q] : ofA)
    for (const auto& [c, d] : ofB)
      if (opposite(orient(p, q, c), orient(p, q, d)) && opposite(orient(c, d, p), orient(c, d, q)))
        return true;
  return false;
}

/// Whether an edge of @p a runs through the inside of @p b somewhere: each edge (whose box meets
/// @p b's) is cut where it meets @p b's boundary, and the middle of each piece is tested strictly
/// inside @p b. That holds at two edges crossing, and where @p a's boundary enters @p b's
/// between points the two share or that lie on the other's edges (abdomen-ct label 15 with
/// --tolerance 1.5 has a 4-point trapezoid under a 4-point diamond, two corners shared and a
/// third on the trapezoid's edge, no corner of either inside the other and no edges crossing;
/// as a piece of their own the two were capped as flat slivers, with no triangle between).
bool boundaryEntersInterior(const PointCloud& cloud, std::span<const PointId> a,
                            std::span<const PointId> b) {
  if (a.size() < 3 || b.size() < 3) return false;
  const Eigen::AlignedBox2d box = gridBox(cloud, b);
  // A cut: where along pq (t), and the point itself when it is a corner (p, q, or one of b's on
  // pq's line). A piece between two corners may run along b's edge: its midpoint is taken as
  // the corners' mean, exact on half-integer coordinates, so the boundary test sees it on the
  // edge. A piece with a crossing at an end is never along b's boundary, and p + t d will do.
  struct Cut {
    double t;
    std::optional<Vec2> corner;
  };
  std::vector<Cut> cuts;
  for (std::size_t i = 0, j = a.size() - 1; i < a.size(); j = i++) {
    const Vec2 &p = cloud[a[j]].grid, &q = cloud[a[i]].grid;
    const Vec2 d = q - p;
    if (d.isZero() || !box.intersects(Eigen::AlignedBox2d(p.cwiseMin(q), p.cwiseMax(q)))) continue;
    cuts.clear();
    cuts.push_back({0.0, p});
    cuts.push_back({1.0, q});
    for (std::size_t m = 0, n = b.size() - 1; m < b.size(); n = m++) {
      const Vec2 &c = cloud[b[n]].grid, &e = cloud[b[m]].grid;
      const double o1 = orient(p, q, c), o2 = orient(p, q, e);
      if (o1 == 0 || o2 == 0) {  // an end of b's edge on the line of pq (collinear: both)
        for (const Vec2* x : {&c, &e})
          if (orient(p, q, *x) == 0) cuts.push_back({(*x - p).dot(d) / d.squaredNorm(), *x});
      } else if ((o1 < 0) != (o2 < 0)) {  // b's edge crosses the line of pq, at p + t d
        const Vec2 f = e - c, g = c - p;
        cuts.push_back(
            {(g.x() * f.y() - g.y() * f.x()) / (d.x() * f.y() - d.y() * f.x()), std::nullopt});
      }
    }
    std::sort(cuts.begin(), cuts.end(), [](const Cut& x, const Cut& y) { return x.t < y.t; });
    for (std::size_t c = 1; c < cuts.size(); ++c) {
      const Cut &from = cuts[c - 1], &to = cuts[c];
      // Pieces off pq (a crossing of its line beyond an end) have no length on it.
      if (!(to.t > from.t) || to.t <= 0.0 || from.t >= 1.0) continue;
      const Vec2 mid = from.corner && to.corner ? Vec2((*from.corner + *to.corner) / 2)
                                                : Vec2(p + d * ((from.t + to.t) / 2));
      if (strictlyInsideGrid(cloud, mid, b)) return true;
    }
  }
  return false;
}

/// Whether the regions of two contours of adjacent slices overlap in projection, touching at
/// boundary points not counted (a contour meeting another at one corner faces nothing): a
/// vertex of one strictly inside the other, an inner point of one inside the other (the same
/// polygon on both slices), or an edge of one running through the other's inside
/// (boundaryEntersInterior: two edges crossing, or a boundary entering the other's between
/// points the two share).
bool interiorsOverlap(const PointCloud& cloud, std::span<const PointId> a,
                      std::span<const PointId> b) {
  if (!gridBox(cloud, a).intersects(gridBox(cloud, b))) return false;
  for (PointId v : a)
    if (strictlyInsideGrid(cloud, cloud[v].grid, b)) return true;
  for (PointId v : b)
    if (strictlyInsideGrid(cloud, cloud[v].grid, a)) return true;
  if (const auto p = interiorPoint(cloud, a); p && strictlyInsideGrid(cloud, *p, b)) return true;
  if (const auto p = interiorPoint(cloud, b); p && strictlyInsideGrid(cloud, *p, a)) return true;
  return boundaryEntersInterior(cloud, a, b) || boundaryEntersInterior(cloud, b, a);
}

/// Added to the length of a saddle's bridge between two points of one contour (fillHole): far
/// above any distance in mm, so such bridges rank after those joining two contours.
constexpr double kSameContour = 1e6;

/// Past this many fillHole calls a job gives up (see Sewer::fillBudget_).
constexpr std::size_t kFillBudget = 2000;
/// Past this many exact crossing tests a job gives up (see Sewer::crossTests_). The pelves'
/// and abdomen-ct's costliest jobs make under 7 million; the long-bone phantom's saddle in its
/// slot slice made 360 million, over 2000 fills, for a tiling no better (December 2026).
constexpr std::size_t kCrossTestBudget = 20'000'000;

/// Stray area (Sewer::strayArea, grid units) above which a fan is re-filled with its lobe or bay
/// capped: a region some voxels wide, where the fan stands a voxel or more from the true
/// surface, not a corner's sliver.
constexpr double kStrayArea = 16.0;

/// The most boundary loops a stray fan's region may have to be re-filled as one hole.
constexpr std::size_t kJoinedLoops = 4;

/// A slice's contour edges (first point, second point) by grid row: those of row r, the ones
/// whose y extent meets [row0 + r, row0 + r + 1), are edges[start[r] .. start[r + 1]).
/// Coordinates beyond any scan (more rows than edges) make one row of all the edges.
struct SliceEdges {
  double row0 = 0;
  bool oneRow = false;
  std::vector<std::uint32_t> start;
  std::vector<std::pair<PointId, PointId>> edges;
};

}  // namespace

/// What the sewing derives from a piece's cloud and patches before it sews (SewingPreparation):
/// the same for every sewing option and for every strategy with the same strayPatches.
struct PreparedPatches {
  std::vector<Vec3> positions;
  std::map<int, std::vector<std::uint32_t>> contoursBySlice;
  std::unordered_map<int, SliceEdges> sliceEdges;  ///< for insideSlice
  std::vector<NodeId> patchLeaf;                   ///< SewingResult::patchLeaf
  /// Each patch's triangles in index-space orientation, less those set aside (prunePatches).
  std::vector<std::vector<Triangle>> patchTriangles;
  std::size_t prunedTriangles = 0;  ///< SewingCounts::prunedPatchTriangles
  /// Every slice pair with contours on either side, in slice order, and the holes its patch
  /// triangles leave (findSlabHoles).
  std::vector<int> slabs;
  std::vector<std::vector<SlabHole>> holes;
  /// What it was made from: the number of points and a hash of the patches (their leaves and
  /// triangles). A preparation of other patches is not taken (SewingPreparation).
  std::pair<std::size_t, std::size_t> madeFrom{0, 0};
};

struct SewingPreparation::Impl {
  /// Indexed by SewingStrategy::strayPatches; each made once under its own lock, so two runs
  /// that need the same one wait for one making.
  std::array<std::mutex, 2> mutex;
  std::array<std::shared_ptr<const PreparedPatches>, 2> held;
  std::atomic<std::size_t> made{0};
};

SewingPreparation::SewingPreparation() : impl_(std::make_unique<Impl>()) {}
SewingPreparation::~SewingPreparation() = default;
SewingPreparation::SewingPreparation(SewingPreparation&&) noexcept = default;
SewingPreparation& SewingPreparation::operator=(SewingPreparation&&) noexcept = default;

void SewingPreparation::clear() {
  for (std::size_t i = 0; i < impl_->held.size(); ++i) {
    const std::lock_guard lock(impl_->mutex[i]);
    impl_->held[i].reset();
  }
}

std::size_t SewingPreparation::size() const {
  std::size_t n = 0;
  for (std::size_t i = 0; i < impl_->held.size(); ++i) {
    const std::lock_guard lock(impl_->mutex[i]);
    n += impl_->held[i] != nullptr;
  }
  return n;
}

std::size_t SewingPreparation::made() const {
  return impl_->made.load();
}

namespace {

/// Whether @p p (grid coordinates) lies inside the region of @p slice's contours.
bool insideSlice(const PointCloud& cloud, const PreparedPatches& prep, const Vec2& p, int slice) {
  // The crossing number over the edges of p's row only: an edge the ray from p crosses spans
  // p.y (crossesRay), so it is bucketed in that row; the others cross nothing.
  const auto it = prep.sliceEdges.find(slice);
  if (it == prep.sliceEdges.end()) return false;
  const SliceEdges& index = it->second;
  const double row = index.oneRow ? 0.0 : std::floor(p.y()) - index.row0;
  if (!(row >= 0 && row < static_cast<double>(index.start.size() - 1))) return false;
  const auto r = static_cast<std::size_t>(row);
  bool in = false;
  for (std::uint32_t e = index.start[r]; e < index.start[r + 1]; ++e)
    if (crossesRay(cloud[index.edges[e].first].grid, cloud[index.edges[e].second].grid, p))
      in = !in;
  return in;
}

/// Buckets every slice's contour edges by the grid rows they span, for insideSlice.
void indexSliceEdges(const PointCloud& cloud, PreparedPatches& prep) {
  for (const auto& [slice, contours] : prep.contoursBySlice) {
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    std::size_t edgeCount = 0;  // a contour has as many edges as points
    for (std::uint32_t c : contours)
      for (PointId v = cloud.contourStart[c]; v < cloud.contourStart[c + 1]; ++v, ++edgeCount) {
        lo = std::min(lo, cloud[v].grid.y());
        hi = std::max(hi, cloud[v].grid.y());
      }
    if (!(lo <= hi)) continue;  // no finite point: inside nothing, as a scan of its edges says
    SliceEdges& index = prep.sliceEdges[slice];
    index.row0 = std::floor(lo);
    index.oneRow = !(std::floor(hi) - index.row0 < static_cast<double>(edgeCount));
    const std::size_t rows =
        index.oneRow ? 1 : static_cast<std::size_t>(std::floor(hi) - index.row0) + 1;
    // Two passes over each contour's edges: count per row, then place.
    std::vector<std::uint32_t> fill(rows + 1, 0);
    auto forEachEdge = [&](const auto& use) {
      for (std::uint32_t c : contours) {
        const PointId first = cloud.contourStart[c], end = cloud.contourStart[c + 1];
        for (PointId v = first; v < end; ++v) {
          const PointId w = v + 1 < end ? v + 1 : first;
          const double y0 = std::min(cloud[v].grid.y(), cloud[w].grid.y());
          const double y1 = std::max(cloud[v].grid.y(), cloud[w].grid.y());
          if (index.oneRow) {
            use(0, v, w);
            continue;
          }
          if (!(y0 >= lo && y1 <= hi)) continue;  // NaN: crosses no ray
          for (auto r = static_cast<std::size_t>(std::floor(y0) - index.row0);
               r <= static_cast<std::size_t>(std::floor(y1) - index.row0); ++r)
            use(r, v, w);
        }
      }
    };
    forEachEdge([&](std::size_t r, PointId, PointId) { ++fill[r + 1]; });
    for (std::size_t r = 0; r < rows; ++r) fill[r + 1] += fill[r];
    index.start = fill;
    index.edges.resize(fill.back());
    forEachEdge([&](std::size_t r, PointId v, PointId w) { index.edges[fill[r]++] = {v, w}; });
  }
}

/// Whether @p t (slice pair k, k + 1) is a wide triangle that strays (Sewer::strayArea).
bool strays(const PointCloud& cloud, const PreparedPatches& prep, const Triangle& t, int k) {
  // Only triangles with a rung (an edge between the slices) longer than this many voxels in
  // plane: between neighbouring contours rungs are about one voxel, and the region tests walk
  // both slices.
  constexpr double kWideRung = 2.0;
  double rung = 0.0;
  for (int e = 0; e < 3; ++e) {
    const auto &p = cloud[t[e]], &q = cloud[t[(e + 1) % 3]];
    if (p.slice != q.slice) rung = std::max(rung, (p.grid - q.grid).norm());
  }
  if (rung <= kWideRung) return false;
  const Vec2 c = gridCentroid(cloud, t);
  return insideSlice(cloud, prep, c, k) == insideSlice(cloud, prep, c, k + 1);
}

/// Whether candidate @p t may not join a slice pair holding @p u (Sewer::crosses), with each
/// triangle's isDegenerate() known.
bool conflicts(std::span<const Vec3> positions, const Triangle& t, bool tDegenerate,
               const Triangle& u, bool uDegenerate) {
  if (tDegenerate || sameCorners(t, u)) return true;  // t's corners are distinct
  if (uDegenerate) return false;
  return trianglesIntersect(positions, t, u);
}

/// Sets aside the patch triangles that cannot stay (see the body), with their strip neighbours.
void prunePatches(const PointCloud& cloud, PreparedPatches& prep, bool strayPatches) {
  // Slice pairs are the unit of correctness: the patch stage's greedy strips may cross each
  // other (oblique walls, fragment ends) or reuse a half-edge (two fans over one rung). Such a
  // triangle cannot be repaired in place, and keeping it makes every later fill around it fail
  // or cross. Set it aside with its strip neighbours, so that the hole it leaves is wide enough
  // for the seam sewing's crossing-aware optimal tiling to re-tile.
  std::vector<Triangle> all;         // every patch triangle, patch by patch
  std::vector<std::size_t> patchOf;  // the patch of each
  for (std::size_t p = 0; p < prep.patchTriangles.size(); ++p)
    for (const Triangle& t : prep.patchTriangles[p]) {
      all.push_back(t);
      patchOf.push_back(p);
    }
  std::vector<char> bad(all.size(), 0);

  // One edge table over every patch triangle (a linear counting sort): a half-edge used twice
  // is two uses of one edge in the same direction; two triangles over the same three corners
  // share every edge, so they meet in one edge's uses too. A corner repeated is no triangle.
  const EdgeTable table = buildEdgeTable(all);
  for (std::size_t r = 0; r < all.size(); ++r)
    if (all[r][0] == all[r][1] || all[r][1] == all[r][2] || all[r][0] == all[r][2]) bad[r] = 1;
  for (std::size_t g = 0; g < table.edgeCount(); ++g) {
    const std::span<const EdgeUse> uses = table.edge(g);
    if (uses.size() < 2) continue;
    const auto forward =
        std::count_if(uses.begin(), uses.end(), [](const EdgeUse& u) { return u.forward; });
    for (const EdgeUse& u : uses)
      if ((u.forward ? forward : static_cast<std::ptrdiff_t>(uses.size()) - forward) > 1)
        bad[u.triangle] = 1;
    for (std::size_t i = 0; i < uses.size(); ++i)
      for (std::size_t j = i + 1; j < uses.size(); ++j) {
        Triangle x = all[uses[i].triangle], y = all[uses[j].triangle];
        std::sort(x.begin(), x.end());
        std::sort(y.begin(), y.end());
        if (x == y) bad[uses[i].triangle] = bad[uses[j].triangle] = 1;
      }
  }

  // Crossing pairs per slice pair: a sweep over the triangles' boxes along x.
  std::vector<std::pair<int, int>> slices(all.size());  // each triangle's lowest, highest slice
  int minSlice = std::numeric_limits<int>::max(), maxSlice = std::numeric_limits<int>::min();
  for (std::size_t r = 0; r < all.size(); ++r) {
    slices[r] = sliceRange(cloud, all[r]);
    minSlice = std::min(minSlice, slices[r].first);
    maxSlice = std::max(maxSlice, slices[r].first);
  }
  std::vector<std::vector<std::size_t>> perSlab(
      all.empty() ? 0 : static_cast<std::size_t>(maxSlice - minSlice) + 1);
  for (std::size_t r = 0; r < all.size(); ++r)
    perSlab[static_cast<std::size_t>(slices[r].first - minSlice)].push_back(r);
  std::vector<Eigen::AlignedBox3d> boxes(all.size());
  std::vector<char> degenerate(all.size());
  for (std::size_t r = 0; r < all.size(); ++r) {
    for (PointId v : all[r]) boxes[r].extend(prep.positions[v]);
    degenerate[r] = isDegenerate(prep.positions, all[r]);
  }
  // The slice pairs in parallel: a triangle is in one slice pair's list only, so each sets its
  // own triangles' marks.
  tbb::parallel_for(std::size_t{0}, perSlab.size(), [&](std::size_t k) {
    std::vector<std::size_t>& members = perSlab[k];
    std::sort(members.begin(), members.end(), [&](std::size_t a, std::size_t b) {
      return boxes[a].min().x() < boxes[b].min().x();
    });
    for (std::size_t a = 0; a < members.size(); ++a)
      for (std::size_t b = a + 1; b < members.size(); ++b) {
        const std::size_t ra = members[a], rb = members[b];
        if (boxes[rb].min().x() > boxes[ra].max().x()) break;
        if (!boxes[ra].intersects(boxes[rb])) continue;
        if (conflicts(prep.positions, all[ra], degenerate[ra], all[rb], degenerate[rb]))
          bad[ra] = bad[rb] = 1;
      }
  });

  // A wide triangle standing over bone or empty space (strays): a strip's end fan across a
  // thin bar to the far side of its own contour, or over a notch. Its far side is no surface.
  if (strayPatches)
    for (std::size_t r = 0; r < all.size(); ++r)
      if (!bad[r] && slices[r].second == slices[r].first + 1 &&
          strays(cloud, prep, all[r], slices[r].first))
        bad[r] = 1;

  // Widen each set-aside region by its edge neighbours (same patch), so the re-tiling has
  // room to go round the strip it crossed.
  constexpr int kRings = 2;
  for (int ring = 0; ring < kRings; ++ring) {
    std::vector<char> grown = bad;
    for (std::size_t g = 0; g < table.edgeCount(); ++g) {
      const std::span<const EdgeUse> uses = table.edge(g);
      for (const EdgeUse& u : uses)
        if (bad[u.triangle])
          for (const EdgeUse& w : uses)
            if (patchOf[w.triangle] == patchOf[u.triangle]) grown[w.triangle] = 1;
    }
    bad = std::move(grown);
  }

  std::vector<std::vector<Triangle>> kept(prep.patchTriangles.size());
  for (std::size_t r = 0; r < all.size(); ++r) {
    if (bad[r])
      ++prep.prunedTriangles;
    else
      kept[patchOf[r]].push_back(all[r]);
  }
  prep.patchTriangles = std::move(kept);
}

/// What a preparation is made from (PreparedPatches::madeFrom): the points, and a hash of every
/// patch's leaf and triangles.
std::pair<std::size_t, std::size_t> madeFrom(const PointCloud& cloud,
                                             const std::vector<LeafPatches>& patchesPerLeaf) {
  std::size_t hash = 0;
  for (const LeafPatches& lp : patchesPerLeaf)
    for (const Patch& patch : lp.patches) {
      boost::hash_combine(hash, lp.leaf);
      boost::hash_combine(hash, patch.triangles.size());
      for (const Triangle& t : patch.triangles) boost::hash_range(hash, t.begin(), t.end());
    }
  return {cloud.size(), hash};
}

/// The patches of @p patchesPerLeaf as the sewing takes them in (PreparedPatches); @p key is
/// madeFrom() of them, when it is kept.
std::shared_ptr<const PreparedPatches> preparePatches(
    const PointCloud& cloud, const TetraTree& tree, const std::vector<LeafPatches>& patchesPerLeaf,
    bool strayPatches, std::pair<std::size_t, std::size_t> key = {}) {
  auto prep = std::make_shared<PreparedPatches>();
  prep->positions = positionsOf(cloud);
  for (std::uint32_t c = 0; c < cloud.contourCount(); ++c)
    if (cloud.contourStart[c + 1] > cloud.contourStart[c])
      prep->contoursBySlice[cloud[cloud.contourStart[c]].slice].push_back(c);
  indexSliceEdges(cloud, *prep);

  const bool mirrored = isMirrored(cloud.frame);
  for (const LeafPatches& lp : patchesPerLeaf) {
    if (lp.leaf >= tree.nodes().size() || !tree.node(lp.leaf).isLeaf())
      throw InputError("sewing: node " + std::to_string(lp.leaf) + " is not a tetra-tree leaf");
    for (const Patch& patch : lp.patches) {
      prep->patchLeaf.push_back(lp.leaf);
      std::vector<Triangle>& tris = prep->patchTriangles.emplace_back();
      for (const Triangle& t : patch.triangles) {
        for (PointId v : t)
          if (v >= cloud.size())
            throw InputError("sewing: a patch names point " + std::to_string(v) +
                             ", but the fragment has " + std::to_string(cloud.size()));
        tris.push_back(mirrored ? flipped(t) : t);
      }
    }
  }
  prep->madeFrom = key;
  prunePatches(cloud, *prep, strayPatches);

  // Each slice pair's patch triangles (the flat ones are left out of hole finding) and their
  // patches.
  std::map<int, std::vector<Triangle>> slabTriangles;
  std::map<int, std::vector<int>> slabOwners;
  for (std::size_t p = 0; p < prep->patchTriangles.size(); ++p)
    for (const Triangle& t : prep->patchTriangles[p]) {
      const auto [lo, hi] = sliceRange(cloud, t);
      if (hi != lo + 1) continue;
      slabTriangles[lo].push_back(t);
      slabOwners[lo].push_back(static_cast<int>(p));
    }
  // Every slice pair that has contours on either side, including the pair below the first slice
  // and above the last: there the whole contours are the stack's caps.
  std::set<int> slabs;
  for (const auto& [k, cs] : prep->contoursBySlice) {
    slabs.insert(k - 1);
    slabs.insert(k);
  }
  // Each slice pair's holes depend on its own contours and patch triangles only: found in
  // parallel.
  static const std::vector<std::uint32_t> kNone;
  static const std::vector<Triangle> kNoTriangles;
  static const std::vector<int> kNoOwners;
  auto inMap = [](const auto& map, int k, const auto& none) -> decltype(none) {
    const auto it = map.find(k);
    return it == map.end() ? none : it->second;
  };
  prep->slabs.assign(slabs.begin(), slabs.end());
  prep->holes.resize(prep->slabs.size());
  tbb::parallel_for(std::size_t{0}, prep->slabs.size(), [&](std::size_t i) {
    const int k = prep->slabs[i];
    prep->holes[i] =
        findSlabHoles(cloud, k, inMap(prep->contoursBySlice, k, kNone),
                      inMap(prep->contoursBySlice, k + 1, kNone),
                      inMap(slabTriangles, k, kNoTriangles), inMap(slabOwners, k, kNoOwners));
  });
  return prep;
}

/// @p prepared's preparation for @p strayPatches, made and kept there when it holds none of
/// these patches; made afresh when there is no @p prepared.
std::shared_ptr<const PreparedPatches> takePrepared(SewingPreparation* prepared,
                                                    const PointCloud& cloud, const TetraTree& tree,
                                                    const std::vector<LeafPatches>& patchesPerLeaf,
                                                    bool strayPatches) {
  if (!prepared) return preparePatches(cloud, tree, patchesPerLeaf, strayPatches);
  SewingPreparation::Impl& impl = prepared->impl();
  const std::size_t slot = strayPatches ? 1 : 0;
  const std::lock_guard lock(impl.mutex[slot]);
  const std::shared_ptr<const PreparedPatches>& held = impl.held[slot];
  if (const auto key = madeFrom(cloud, patchesPerLeaf); !held || held->madeFrom != key) {
    impl.held[slot] = preparePatches(cloud, tree, patchesPerLeaf, strayPatches, key);
    ++impl.made;
  }
  return impl.held[slot];
}

// Boxed triangles bucketed on a grid over their xy extent, for the many small queries of one
// strip tiling: the optimal tiling asks about 2 n m candidates, each against the slab's
// triangles near the hole, and a ring of two whole contours has hundreds on each side. A short
// list is scanned whole.
class BoxGrid {
 public:
  using Item = std::pair<Eigen::AlignedBox3d, std::size_t>;  ///< a box and a soup index
  BoxGrid(std::vector<Item> items, const Eigen::AlignedBox3d& reach) : items_(std::move(items)) {
    if (items_.size() < kScanBelow || reach.isEmpty()) return;
    origin_ = reach.min().head<2>();
    const Eigen::Vector2d extent = (reach.max() - reach.min()).head<2>();
    // About one item per cell on a square-ish grid.
    const double side = std::max(std::sqrt(extent.x() * extent.y() / double(items_.size())),
                                 std::max(extent.x(), extent.y()) / 1024.0);
    // Scanned whole when the grid cannot be laid (no extent, or coordinates so large that the
    // extent is not finite).
    if (!(side > 0) || !std::isfinite(side) || !std::isfinite(extent.x() / side) ||
        !std::isfinite(extent.y() / side))
      return;
    cell_ = side;
    nx_ = static_cast<int>(extent.x() / side) + 1;
    ny_ = static_cast<int>(extent.y() / side) + 1;
    start_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_) + 1, 0);
    for (int pass = 0; pass < 2; ++pass) {
      std::vector<std::uint32_t> fill;
      if (pass == 1) {
        for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
        // Items far larger than the cells (a long cap triangle over a short hole) would fill
        // every cell's list: then the list is scanned whole instead.
        if (start_.back() > kMaxMembersPerItem * items_.size()) {
          start_.clear();
          return;
        }
        members_.resize(start_.back());
        fill.assign(start_.begin(), start_.end() - 1);
      }
      for (std::uint32_t i = 0; i < items_.size(); ++i) {
        const auto [x0, y0, x1, y1] = cells(items_[i].first);
        for (int y = y0; y <= y1; ++y)
          for (int x = x0; x <= x1; ++x) {
            const std::size_t c = static_cast<std::size_t>(y) * nx_ + static_cast<std::size_t>(x);
            if (pass == 0)
              ++start_[c + 1];
            else
              members_[fill[c]++] = i;
          }
      }
    }
    seen_.assign(items_.size(), 0);
  }

  /// Calls @p visit(index) once for each item whose box meets @p box, until it returns false.
  template <typename Visit>
  void forEachNear(const Eigen::AlignedBox3d& box, Visit&& visit) const {
    if (start_.empty()) {
      for (const auto& [b, u] : items_)
        if (box.intersects(b) && !visit(u)) return;
      return;
    }
    ++stamp_;
    const auto [x0, y0, x1, y1] = cells(box);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const std::size_t c = static_cast<std::size_t>(y) * nx_ + static_cast<std::size_t>(x);
        for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k) {
          const std::uint32_t i = members_[k];
          if (seen_[i] == stamp_) continue;
          seen_[i] = stamp_;
          if (box.intersects(items_[i].first) && !visit(items_[i].second)) return;
        }
      }
  }

 private:
  static constexpr std::size_t kScanBelow = 48;
  static constexpr std::size_t kMaxMembersPerItem = 64;
  std::array<int, 4> cells(const Eigen::AlignedBox3d& b) const {
    auto at = [&](double v, double o, int n) {  // clamped before the cast (boxes reach past)
      const double c = std::floor((v - o) / cell_);
      return c >= n - 1 ? n - 1 : c > 0 ? static_cast<int>(c) : 0;  // NaN: cell 0
    };
    return {at(b.min().x(), origin_.x(), nx_), at(b.min().y(), origin_.y(), ny_),
            at(b.max().x(), origin_.x(), nx_), at(b.max().y(), origin_.y(), ny_)};
  }

  std::vector<Item> items_;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  double cell_ = 1;
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> start_, members_;
  mutable std::vector<std::uint32_t> seen_;
  mutable std::uint32_t stamp_ = 0;
};

/// The exact crossing tests one piece's sewing has made, over every strategy's run, against
/// its limit (SewingOptions::workPerPoint); and the caller's request to stop.
struct SewingWork {
  std::size_t tests = 0;
  std::size_t limit = std::numeric_limits<std::size_t>::max();
  const std::atomic<bool>* cancel = nullptr;  ///< the caller's
  /// The runs in turn publish their count here (at each fill) for a run sewn ahead.
  std::atomic<std::size_t>* published = nullptr;
  /// A run sewn ahead (sewFragment's RunAhead): stop when not needed, and when its tests and
  /// those of the runs in turn (@p inTurn) reach @p total, the whole limit: then the same run
  /// in turn would have had fewer left, and it is sewn again anyway.
  const std::atomic<bool>* abandon = nullptr;
  const std::atomic<std::size_t>* inTurn = nullptr;
  std::size_t total = std::numeric_limits<std::size_t>::max();

  bool spent() const { return tests >= limit; }
  void stopIfCancelled() const {
    if (cancel && cancel->load(std::memory_order_relaxed)) throw Cancelled();
    if (published) published->store(tests, std::memory_order_relaxed);
    if (abandon && abandon->load(std::memory_order_relaxed)) throw Cancelled();
    if (inTurn && tests + inTurn->load(std::memory_order_relaxed) >= total) throw Cancelled();
  }
};

class Sewer {
 public:
  /// @p prep: the patches prepared for @p strategy's strayPatches (preparePatches). @p known,
  /// when given, is the memo of an earlier soup over the same points (the last one sewn or
  /// validated): the repair's first search takes the pairs it holds from it.
  Sewer(const PointCloud& cloud, const TetraTree& tree, const SewingOptions& options,
        SewingStrategy strategy, SewingWork& work, std::shared_ptr<const PreparedPatches> prep,
        const CrossingMemo* known)
      : cloud_(cloud),
        tree_(tree),
        options_(options),
        prep_(std::move(prep)),
        positions_(prep_->positions),
        patchTriangles_(prep_->patchTriangles),
        contoursBySlice_(prep_->contoursBySlice),
        strategy_(strategy),
        work_(work),
        known_(known) {}

  SewingResult run();
  /// Whether the fallback met a loop the seam fallback would try (SewingStrategy::seamFallback).
  bool seamFallbackMet() const { return seamFallbackMet_; }
  /// The returned soup's open and non-manifold edges with its pinched vertices, and its
  /// components, when the last repair round counted them on it (none changed since; the final
  /// flip of a mirrored frame turns every triangle, which changes none of these counts).
  std::optional<std::pair<std::size_t, std::size_t>> knownDefects() const { return knownDefects_; }

 private:
  /// The slab's crossing cost for one fill's candidate triangles (tileChains extraCost): per
  /// triangle already in slice pair (k, k + 1) that it crosses, +infinity when @p forbid (only
  /// crossing-free tilings), else kCrossingCost (the fewest crossings, then the least area).
  std::function<double(const Triangle&)> slabCost(int k, std::span<const PointId> lower,
                                                  std::span<const PointId> upper,
                                                  bool forbid) const;
  /// Where chord a-b (two points of one slice of pair k, k + 1) lies: false when it meets a
  /// contour edge of either slice, else whether it is inside its own slice's region and inside
  /// the other slice's.
  bool chordRegions(PointId a, PointId b, int k, bool& insideOwn, bool& insideOther) const;
  bool bridgeInCleft(PointId a, PointId b, int k) const;
  /// The ids of contour @p c, in loop order.
  std::vector<PointId> contourIds(std::uint32_t c) const;
  /// The first contour of @p slice whose region overlaps @p contour's (interiorsOverlap).
  /// Skips contour @p except (a partner already known).
  std::optional<std::uint32_t> facedContour(std::span<const PointId> contour, int slice,
                                            std::optional<std::uint32_t> except = {}) const;
  /// Whether @p p (grid coordinates) lies inside the region of @p slice's contours.
  bool insideSlice(const Vec2& p, int slice) const;
  /// The projected area (grid units) of @p tris' wide slice-pair triangles that stand where no
  /// surface is: centroid inside both slices' regions (the bone's inside) or outside both
  /// (empty space). A strip between two contours lies where exactly one slice has bone.
  /// The area of @p t projected on the slice plane (grid units).
  double gridArea(const Triangle& t) const {
    return 0.5 * std::abs(orient(cloud_[t[0]].grid, cloud_[t[1]].grid, cloud_[t[2]].grid));
  }
  double strayArea(std::span<const Triangle> tris, int k) const;
  /// Whether @p t (slice pair k, k + 1) is a wide triangle that strays (see strayArea).
  bool strays(const Triangle& t, int k) const;
  /// Why a ledge is looked for: every strip folds (shortest ledges first, the first that tiles
  /// wins), or the strip is a fan standing over empty space or bone (longest ledges first, one
  /// that takes most of the stray area away wins).
  enum class LedgeSearch { Folds, Strays };
  bool fillOverhang(const std::vector<PointId>& loop, int k, std::vector<Triangle>& out,
                    std::vector<std::vector<PointId>>& polylines, bool& branched,
                    LedgeSearch search, double strayBefore = 0.0);
  /// A stray fan's hole (while polishing) tiled as one terrain over its own points: flat
  /// triangles where one slice has bone over the other's empty space, sloped ones elsewhere;
  /// see the definition. True when it takes most of @p strayBefore away (the caller records the
  /// hole's chains, as for its strips).
  bool fillTerrain(const std::vector<PointId>& loop, int k, std::vector<Triangle>& out,
                   double strayBefore);
  /// fillTerrain's search: the least weighted-area tiling of @p loop that crosses nothing
  /// (neither the slice pair's soup, the running fill, nor itself), if one is found.
  std::optional<std::vector<Triangle>> terrainTiles(const std::vector<PointId>& loop, int k);
  /// A stray fan's hole (while polishing) whose chains meet their partners in another order:
  /// walls where the chains run together, the rest as terrains; see the definition.
  bool fillWalls(const std::vector<PointId>& loop, int k, std::vector<Triangle>& out,
                 double strayBefore);
  /// Re-fills the seams, rings and branches whose triangles stray (strayArea), on a clean soup,
  /// with their lobes and bays capped; see the definition.
  void polishStrayFans();
  /// Turns slice pair @p k's @p holes (findSlabHoles) into seam, ring and cap jobs.
  void planSlab(int k, const std::vector<SlabHole>& holes);
  void runJob(const Job& job);
  bool fillHole(const std::vector<PointId>& loop, int k, std::vector<Triangle>& out,
                std::vector<std::vector<PointId>>& polylines, bool& branched);
  /// A job's fill (a seam, a ring, a stray fan's re-fill, a loop of the seam fallback): fillHole
  /// on @p loop with the whole of both budgets, @p tris the running fill (pending_).
  bool fillJob(const std::vector<PointId>& loop, int k, std::vector<Triangle>& tris,
               std::vector<std::vector<PointId>>& polylines, bool& branched);
  /// fillHole's work, past the look-up of the sub-holes that failed before (failedFills_).
  bool fillHoleOnce(const std::vector<PointId>& loop, int k, std::vector<Triangle>& out,
                    std::vector<std::vector<PointId>>& polylines, bool& branched);
  /// The key of a fill attempt in failedFills_: what its outcome depends on (see fillHole).
  std::vector<PointId> fillKey(const std::vector<PointId>& loop) const;
  bool fillBudgetsLeft() const {
    return fillBudget_ > 0 && crossTests_ <= kCrossTestBudget && !work_.spent();
  }
  void runFallback();
  /// Joins @p hole (a loop inside @p loop's projection, of the other orientation) to @p loop by
  /// the shortest bridge that leaves both into the region between them and whose projection meets
  /// no edge of @p loops, walked both ways; false when none of the closest is. @p sign: +1 when
  /// @p loop is counter-clockwise in grid coordinates, -1 when clockwise.
  bool keyholeInto(std::vector<PointId>& loop, const std::vector<PointId>& hole,
                   const std::vector<std::vector<PointId>>& loops, int sign) const;
  /// Joins @p other into @p loop at their closest pair of points, walked both ways (a keyhole),
  /// the way a polygon with holes is made simple. Only a rung (ends on two slices) is a bridge
  /// when any pair is one: a chord within one slice would be walked twice by one chain. With no
  /// rung the closest pair is used when @p chordIfNoRung, else nothing is joined (false). With
  /// @p simplePointsOnly, a point either loop walks twice (a bridge's end, a pinch) is not joined
  /// to: on which side of it the other loop would go is not one place; nor is a point the two
  /// loops share (a pinch).
  bool keyhole(std::vector<PointId>& loop, const std::vector<PointId>& other, bool chordIfNoRung,
               bool simplePointsOnly = false) const;
  /// The final repair (SewingOptions::repairRounds): returns true when the soup is free of
  /// crossings and pinched vertices.
  bool repairRound(int round);
  /// @p component: componentLabels() of the soup.
  std::size_t mergeIslands(const std::vector<std::pair<int, int>>& slices,
                           const std::vector<std::size_t>& component, std::vector<char>& drop,
                           bool overlaps) const;
  /// Drops the soup triangles flagged in @p drop, keeping the step log a replay of the soup,
  /// from the slab index, and from the guard unless they are out of it already (@p inGuard).
  void dropTriangles(const std::vector<char>& drop, bool inGuard = true);
  void rebuildSlabIndex();
  /// Takes the repair's least defective soup (best_) back, with the guard and the slab index
  /// rebuilt for it: they were the later soup's.
  void restoreBest();
  /// Returns the boundary edges left on the soup (its other pieces keep theirs: pieces share no
  /// edge).
  std::size_t dropOpenFlatPieces();
  bool dropTJunctions();
  /// Joins the whole contours of slice pair (@p k, k + 1) to the holes or contours they face,
  /// or caps them.
  void joinWholeContours(int k, std::vector<std::vector<PointId>>& open,
                         std::vector<std::vector<PointId>>& whole);
  void addStep(SewKind kind, NodeId node, std::array<int, 2> patches, int slice,
               const std::vector<Triangle>& triangles, std::vector<std::vector<PointId>> polylines,
               double widthMm);
  bool exists(PointId a, PointId b) const { return guard_.hasEdge(a, b); }
  /// True when a triangle of @p tris crosses a triangle already in slice pair (k, k + 1) or in
  /// the caps on its two slices (the only triangles a slice-pair fill can meet).
  bool crossesSlab(const std::vector<Triangle>& tris, int k) const {
    return crossingsWithSlab(tris, k, true, true) > 0;
  }
  /// Crossing pairs of @p tris with slice pair k's triangles and among themselves (with
  /// @p withPending, with the running fill's too); with @p firstOnly it stops at the first.
  std::size_t crossingsWithSlab(const std::vector<Triangle>& tris, int k, bool withPending,
                                bool firstOnly) const;
  /// Slice pair k's soup triangles whose box meets @p reach, with their boxes.
  std::vector<BoxGrid::Item> nearInSlab(const Eigen::AlignedBox3d& reach, int k) const;
  Eigen::AlignedBox3d boxOf(const Triangle& t) const;
  /// How many pairs of a triangle of @p tris and one already in slice pair (k, k + 1), or two of
  /// @p tris, intersect.
  std::size_t countCrossings(const std::vector<Triangle>& tris, int k) const {
    return crossingsWithSlab(tris, k, false, false);
  }
  void registerTriangle(std::size_t index);
  /// Whether candidate @p t may not join a slice pair holding @p u: they intersect beyond what
  /// they share, or @p t repeats @p u's corners (a double cover), or @p t is degenerate (zero
  /// area: never a valid triangle). A degenerate @p u is the validators' to count.
  bool crosses(const Triangle& t, const Triangle& u) const;
  /// The test of crosses(), not counted against a job's budget: safe from several threads.
  bool conflicts(const Triangle& t, const Triangle& u) const;
  /// conflicts() with each triangle's isDegenerate() known.
  bool conflicts(const Triangle& t, bool tDegenerate, const Triangle& u, bool uDegenerate) const;
  /// Fills of one job may recurse through nested saddles, each trying several bridges: past
  /// this many fillHole calls a job gives up (its hole is left for the fallback).
  std::size_t fillBudget_ = 0;
  /// Exact crossing tests (crosses()) made by the current job's fills: past kCrossTestBudget a
  /// job gives up too. The fill count alone lets a saddle in a crowded slice pair retry wide
  /// fills a thousand times.
  mutable std::size_t crossTests_ = 0;
  /// The current job's fill attempts that failed with budget left, by fillKey, with what each
  /// cost (fillHole calls, exact crossing tests); a repeat fails at once and is charged as much.
  struct FailedFill {
    std::size_t fills = 0, tests = 0;
  };
  std::map<std::vector<PointId>, FailedFill> failedFills_;
  /// A job's (or a re-fill's) fills start with the whole of both budgets.
  void resetFillBudgets() {
    failedFills_.clear();
    fillBudget_ = kFillBudget;
    crossTests_ = 0;
  }

  const PointCloud& cloud_;
  const TetraTree& tree_;
  const SewingOptions& options_;
  /// The patches as the sewing takes them in (preparePatches), and references into it.
  std::shared_ptr<const PreparedPatches> prep_;
  const std::vector<Vec3>& positions_;
  const std::vector<std::vector<Triangle>>& patchTriangles_;  ///< index-space orientation
  const std::map<int, std::vector<std::uint32_t>>& contoursBySlice_;
  HalfEdgeGuard guard_;
  SewingResult result_;
  std::map<NodeId, std::vector<Job>> jobs_;
  std::vector<Job> caps_;
  /// The soup triangles of each slice pair with their boxes: a fill's scan for the ones near it
  /// reads one array instead of each triangle's corners.
  std::unordered_map<int, std::vector<BoxGrid::Item>> slabIndex_;
  /// The loop each seam or branch job filled, by its step's index (polishStrayFans re-fills it).
  std::unordered_map<std::size_t, std::vector<PointId>> stepLoops_;
  bool strict_ = true;             ///< fillHole accepts only crossing-free tilings (first attempt)
  bool comparingBridges_ = false;  ///< an outer saddle is comparing its bridges
  SewingStrategy strategy_;
  SewingWork& work_;         ///< shared by the strategies' runs: crosses() counts into it
  bool inOverhang_ = false;  ///< fillOverhang is running (no nested ledges)
  bool polishing_ = false;   ///< polishStrayFans is re-filling (stray fans get ledges)
  /// The points where the region a polish re-fill replaces touches itself (sorted): the
  /// re-fill may have several fans there too (its caller checks the soup round them).
  std::vector<PointId> pinchesAllowed_;
  bool pinchesOnly(const std::vector<PointId>& pinched) const {
    return std::all_of(pinched.begin(), pinched.end(), [&](PointId v) {
      return std::binary_search(pinchesAllowed_.begin(), pinchesAllowed_.end(), v);
    });
  }
  bool seamFallbackMet_ = false;  ///< runFallback met a loop the seam fallback tries
  std::optional<std::pair<std::size_t, std::size_t>> knownDefects_;  ///< knownDefects()
  bool underBar_ = false;         ///< filling the two sides of a saddle's bridge under a bar
  int fillDepth_ = 0;             ///< fillHole calls on the stack
  std::size_t bridgesTried_ = 6;  ///< bridges a saddle tries, closest first (more in repairs)
  const std::vector<Triangle>* pending_ = nullptr;  ///< the running fill's triangles so far
  std::optional<SewingResult> best_;  ///< the repair's least defective soup (counts.unrepaired)
  /// Whether guard_ holds the whole soup (false after a rebuild the soup's half-edges refused).
  bool guardInStep_ = true;
  /// best_'s crossings and pinched vertices, then its islands left to merge.
  std::pair<std::size_t, std::size_t> bestRank_{};
  /// Bumped at every change of the soup's triangles (a step's added, some dropped, an earlier
  /// soup restored): what was found on the soup holds while this is unchanged.
  std::size_t soupRevision_ = 0;
  /// The soup's edge table, components and pinched vertices as the last repair round found them
  /// (at revision `revision`): taken by dropOpenFlatPieces and by sewFragment's defect count
  /// when nothing changed since, as on a soup the first round finds clean.
  struct Topology {
    std::size_t revision = 0;
    EdgeTable table;
    std::vector<std::size_t> component;
    std::size_t pinched = 0;
  };
  std::optional<Topology> topology_;
  /// topology_ when it is of the soup as it is now.
  const Topology* currentTopology() const {
    return topology_ && topology_->revision == soupRevision_ ? &*topology_ : nullptr;
  }
  /// Soup triangles before this index are free of crossings among themselves (the repair's
  /// last detection saw them all and took out every one involved in a crossing).
  std::size_t freshFrom_ = 0;
  const CrossingMemo* known_ = nullptr;
  CrossingMemo searched_;  ///< the memo of the soup the repair searched whole (its first round)
  /// Crossings of a candidate triangle with the soup, counted once per top-level fill (the soup
  /// does not change during one; fillHole clears this on entry at depth 0).
  struct TriangleHash {
    std::size_t operator()(const Triangle& t) const {
      std::uint64_t h = t[0];
      h = h * 0x9e3779b97f4a7c15ULL ^ t[1];
      h = h * 0x9e3779b97f4a7c15ULL ^ t[2];
      return static_cast<std::size_t>(h ^ (h >> 31));
    }
  };
  mutable std::unordered_map<Triangle, std::uint32_t, TriangleHash> soupCrossings_;
};

// Scanning the slab's list once per fill for the fill's box, not once per new triangle: a slice
// pair holds a few triangles per contour point, so the per-triangle scan grew as points per
// slice squared.
std::vector<BoxGrid::Item> Sewer::nearInSlab(const Eigen::AlignedBox3d& reach, int k) const {
  std::vector<BoxGrid::Item> near;
  if (auto it = slabIndex_.find(k); it != slabIndex_.end())
    for (const BoxGrid::Item& item : it->second)
      if (item.first.intersects(reach)) near.push_back(item);
  return near;
}

Eigen::AlignedBox3d Sewer::boxOf(const Triangle& t) const {
  Eigen::AlignedBox3d b;
  for (PointId v : t) b.extend(positions_[v]);
  return b;
}

std::size_t Sewer::crossingsWithSlab(const std::vector<Triangle>& tris, int k, bool withPending,
                                     bool firstOnly) const {
  // Each box once: the pairs among the fill's own triangles and the pending ones reuse them.
  std::vector<Eigen::AlignedBox3d> boxes, pendingBoxes;
  boxes.reserve(tris.size());
  Eigen::AlignedBox3d reach;
  for (const Triangle& t : tris) reach.extend(boxes.emplace_back(boxOf(t)));
  const std::vector<BoxGrid::Item> near = nearInSlab(reach, k);
  if (withPending && pending_)
    for (const Triangle& tp : *pending_) pendingBoxes.push_back(boxOf(tp));
  std::size_t n = 0;
  auto count = [&](const Triangle& t, const Eigen::AlignedBox3d& bt, const Triangle& u,
                   const Eigen::AlignedBox3d& bu) {
    n += bt.intersects(bu) && crosses(t, u);
    return firstOnly && n > 0;
  };
  for (std::size_t a = 0; a < tris.size(); ++a) {
    for (const auto& [bu, u] : near)
      if (count(tris[a], boxes[a], result_.soup.triangles[u], bu)) return n;
    for (std::size_t b = a + 1; b < tris.size(); ++b)
      if (count(tris[a], boxes[a], tris[b], boxes[b])) return n;
    for (std::size_t p = 0; p < pendingBoxes.size(); ++p)
      if (count(tris[a], boxes[a], (*pending_)[p], pendingBoxes[p])) return n;
  }
  return n;
}

bool Sewer::crosses(const Triangle& t, const Triangle& u) const {
  ++crossTests_;
  ++work_.tests;
  return conflicts(t, u);
}

bool Sewer::conflicts(const Triangle& t, const Triangle& u) const {
  return conflicts(t, isDegenerate(positions_, t), u, isDegenerate(positions_, u));
}

bool Sewer::conflicts(const Triangle& t, bool tDegenerate, const Triangle& u,
                      bool uDegenerate) const {
  return fm::conflicts(positions_, t, tDegenerate, u, uDegenerate);
}

void Sewer::registerTriangle(std::size_t index) {
  const Triangle& t = result_.soup.triangles[index];
  const auto [lo, hi] = sliceRange(cloud_, t);
  const BoxGrid::Item item{boxOf(t), index};
  if (hi == lo) {  // a cap or a flat fallback triangle touches both pairs of its slice
    slabIndex_[lo - 1].push_back(item);
    slabIndex_[lo].push_back(item);
  } else {
    for (int k = lo; k < hi; ++k) slabIndex_[k].push_back(item);
  }
}

std::function<double(const Triangle&)> Sewer::slabCost(int k, std::span<const PointId> lower,
                                                       std::span<const PointId> upper,
                                                       bool forbid) const {
  Eigen::AlignedBox3d reach;
  for (PointId v : lower) reach.extend(positions_[v]);
  for (PointId v : upper) reach.extend(positions_[v]);
  // Every candidate lies in the chains' box: only the slab's triangles meeting it can matter.
  std::vector<BoxGrid::Item> near = nearInSlab(reach, k);
  std::vector<std::pair<Eigen::AlignedBox3d, Triangle>> nearPending;
  if (pending_)  // the strips this fill made already (the other side of a saddle's bridge)
    for (const Triangle& tp : *pending_)
      if (const Eigen::AlignedBox3d b = boxOf(tp); b.intersects(reach))
        nearPending.emplace_back(b, tp);
  // The tiling evaluates about 2 n m candidate triangles, each against every nearby slab
  // triangle with exact predicates. Past this many tests (a wide hole in a crowded slice pair)
  // the tiling goes by area alone and is checked for crossings once, afterwards (fillHole).
  constexpr double kMaxCrossingTests = 2e7;
  if (2.0 * static_cast<double>(lower.size()) * static_cast<double>(upper.size()) *
          static_cast<double>(near.size() + nearPending.size()) >
      kMaxCrossingTests)
    return nullptr;
  // Far above any strip's area (mm^2): one crossing fewer always wins.
  constexpr double kCrossingCost = 1e9;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  auto grid = std::make_shared<const BoxGrid>(std::move(near), reach);
  // Only the sub-holes of a saddle (depth 2 on) meet the same candidates again, once per
  // bridge tried; a plain strip or ring asks about each candidate once, and would only pay for
  // the table.
  const bool remember = fillDepth_ >= 2;
  return [this, grid, nearPending = std::move(nearPending), forbid, remember](const Triangle& t) {
    const Eigen::AlignedBox3d bt = boxOf(t);
    // The soup does not change within one fill (its sub-holes, a saddle's bridge trials), and
    // any soup triangle whose box meets the candidate's is in every such near list (the
    // candidate lies in each reach): a candidate's crossings with the soup are counted once
    // per fill. A count cut short (forbid) is not kept.
    std::uint32_t crossings = 0;
    const auto it = remember ? soupCrossings_.find(t) : soupCrossings_.end();
    if (it != soupCrossings_.end()) {
      crossings = it->second;
    } else {
      grid->forEachNear(bt, [&](std::size_t u) {
        if (crosses(t, result_.soup.triangles[u])) ++crossings;
        return !(forbid && crossings > 0);
      });
      if (remember && (!forbid || crossings == 0)) soupCrossings_.emplace(t, crossings);
    }
    if (forbid && crossings > 0) return kInf;
    for (const auto& [b, u] : nearPending)
      if (bt.intersects(b) && crosses(t, u)) {
        if (forbid) return kInf;
        ++crossings;
      }
    return kCrossingCost * crossings;
  };
}

void Sewer::planSlab(int k, const std::vector<SlabHole>& holes) {
  std::vector<std::vector<PointId>> open, whole;
  std::vector<std::vector<int>> openPatches;
  for (const SlabHole& hole : holes) {
    if (!hole.closed || hole.loop.size() < 2) continue;
    if (sliceRuns(cloud_, hole.loop).size() == 1) {
      whole.push_back(hole.loop);  // a whole contour no patch touched on this side
      continue;
    }
    open.push_back(hole.loop);
    openPatches.push_back(hole.patches);
  }
  const std::size_t holesFound = open.size();
  std::vector<std::size_t> traced;
  for (const auto& loop : open) traced.push_back(loop.size());
  joinWholeContours(k, open, whole);  // whole contours go into the hole they face, or are capped

  for (std::size_t h = 0; h < open.size(); ++h) {
    const std::vector<PointId>& loop = open[h];
    Job job;
    job.slice = k;
    job.loop = loop;
    const bool fromWhole = h >= holesFound;  // two whole contours facing: a ring
    if (fromWhole) job.kind = SewKind::Ring;
    const std::vector<int> none;
    const std::vector<int>& patches = fromWhole ? none : openPatches[h];
    if (fromWhole) {
      job.node = tree_.leafOf(loop[0]);
      for (PointId v : loop) job.node = commonAncestor(tree_, job.node, tree_.leafOf(v));
    } else {
      job.node = patches.empty() ? kRootNode : result_.patchLeaf[patches.front()];
      for (int p : patches) job.node = commonAncestor(tree_, job.node, result_.patchLeaf[p]);
      if (loop.size() > traced[h])  // a keyhole took in a whole contour: its cones too
        for (PointId v : loop) job.node = commonAncestor(tree_, job.node, tree_.leafOf(v));
    }
    for (std::size_t i = 0; i < 2 && i < patches.size(); ++i)
      job.patches[i] = patches[static_cast<std::size_t>(i)];
    if (!fromWhole) {
      for (const auto& r : sliceRuns(cloud_, loop))
        job.widthMm = std::max(job.widthMm, distanceMm(cloud_, r.front(), r.back()));
      if (job.widthMm > options_.maxGapMm && job.node != kRootNode) {
        job.node = kRootNode;
        ++result_.counts.deferredGaps;
      }
    }
    jobs_[job.node].push_back(std::move(job));
  }
}

/// One pass over both slices' contour edges: the midpoint's crossing number per slice, and the
/// chord against each edge near it.
bool Sewer::chordRegions(PointId a, PointId b, int k, bool& insideOwn, bool& insideOther) const {
  const Vec2 &p = cloud_[a].grid, &q = cloud_[b].grid;
  const Vec2 lo = p.cwiseMin(q), hi = p.cwiseMax(q), mid = 0.5 * (p + q);
  bool inside[2] = {false, false};
  for (int side = 0; side < 2; ++side) {
    auto it = contoursBySlice_.find(k + side);
    if (it == contoursBySlice_.end()) continue;
    for (std::uint32_t c : it->second) {
      const PointId first = cloud_.contourStart[c], end = cloud_.contourStart[c + 1];
      for (PointId v = first; v < end; ++v) {
        const Vec2& e0 = cloud_[v].grid;
        const Vec2& e1 = cloud_[v + 1 < end ? v + 1 : first].grid;
        // Crossing number for the midpoint, then the chord against the edge.
        if (crossesRay(e0, e1, mid)) inside[side] = !inside[side];
        if (std::max(e0.x(), e1.x()) < lo.x() || std::min(e0.x(), e1.x()) > hi.x() ||
            std::max(e0.y(), e1.y()) < lo.y() || std::min(e0.y(), e1.y()) > hi.y())
          continue;
        if (segmentsMeet(p, q, e0, e1)) return false;
      }
    }
  }
  const int own = cloud_[a].slice - k;
  insideOwn = inside[own];
  insideOther = inside[1 - own];
  return true;
}

std::vector<PointId> Sewer::contourIds(std::uint32_t c) const {
  std::vector<PointId> ids(cloud_.contourStart[c + 1] - cloud_.contourStart[c]);
  std::iota(ids.begin(), ids.end(), cloud_.contourStart[c]);
  return ids;
}

std::optional<std::uint32_t> Sewer::facedContour(std::span<const PointId> contour, int slice,
                                                 std::optional<std::uint32_t> except) const {
  const Eigen::AlignedBox2d box = gridBox(cloud_, contour);
  if (auto it = contoursBySlice_.find(slice); it != contoursBySlice_.end())
    for (std::uint32_t c : it->second) {
      if (c == except) continue;
      // Regions whose boxes are apart cannot overlap: the exact test walks both contours.
      Eigen::AlignedBox2d near;
      for (PointId v = cloud_.contourStart[c]; v < cloud_.contourStart[c + 1]; ++v)
        near.extend(cloud_[v].grid);
      if (box.intersects(near) && interiorsOverlap(cloud_, contour, contourIds(c))) return c;
    }
  return std::nullopt;
}

/// Whether a saddle's bridge a-b (two points of one slice) lies in the cleft between the
/// branches: the region of the slice pair's projection that one slice covers and the other does
/// not. Between two branches of slice k + 1 over one contour of slice k, that is inside slice k
/// and outside slice k + 1; between two contours of one slice under one contour of the other, the
/// reverse. There the surface really does run from one branch to the other, nearly flat; a
/// bridge elsewhere spans empty space or the bone's inside, and its strips fold (crossing pairs)
/// or stand far from the true surface (Hausdorff distance to marching cubes). The test: the
/// chord meets no contour edge of either slice, and its midpoint is in one slice's region only.
bool Sewer::bridgeInCleft(PointId a, PointId b, int k) const {
  bool own = false, other = false;
  return chordRegions(a, b, k, own, other) && own != other;
}

bool Sewer::insideSlice(const Vec2& p, int slice) const {
  return fm::insideSlice(cloud_, *prep_, p, slice);
}

bool Sewer::strays(const Triangle& t, int k) const {
  return fm::strays(cloud_, *prep_, t, k);
}

double Sewer::strayArea(std::span<const Triangle> tris, int k) const {
  double area = 0.0;
  for (const Triangle& t : tris)
    if (strays(t, k)) area += gridArea(t);
  return area;
}

/// An overhang: part of one slice's chain of a hole reaches over a region where the other slice
/// has no bone (a ledge beginning at slice k + 1, or ending at slice k). A strip from that long
/// chain to the short chain facing it is a fan that folds over itself however it is chosen; the
/// true surface there is the ledge's flat face. So the ledge is cut off the chain by a chord
/// inside its own slice's region and outside the other's, capped flat over its own points (ear
/// clipping, no new vertex), and the rest of the hole is tiled as usual. Shortest ledges first
/// (on the pelves the ledges that work span 2 to 60 points, and the search stays cheap); tried
/// only when every strip tiling of the hole crosses the slab. For a stray fan
/// (LedgeSearch::Strays, polishStrayFans) the longest first, the chord may also close a bay
/// (outside its own slice's region, inside the other's: a ceiling), and a ledge wins only if the
/// rest's stray area is under half @p strayBefore.
bool Sewer::fillOverhang(const std::vector<PointId>& loop, int k, std::vector<Triangle>& out,
                         std::vector<std::vector<PointId>>& polylines, bool& branched,
                         LedgeSearch search, double strayBefore) {
  // Folds: only for a hole as the plan traced it: inside a saddle's bridge trials the search
  // would run once per bridge tried, and the bridges have their own choice. Strays: while
  // polishing, where a stray fan is mostly found inside a saddle (the sub-hole a bridge leaves),
  // and on the two sides of a bridge under a bar (underBar_), whose strips reach along the
  // rest of the bar; not in the strategies without ledges.
  if (inOverhang_) return false;
  if (search == LedgeSearch::Folds && (!strategy_.ledges || fillDepth_ != 1)) return false;
  if (search == LedgeSearch::Strays && !polishing_ && !(underBar_ && strategy_.ledges))
    return false;
  const std::vector<std::vector<PointId>> runs = sliceRuns(cloud_, loop);
  if (runs.size() != 2) return false;
  inOverhang_ = true;
  // A stray fan's lobe or bay is most of the long chain, so its chord is among the longest. The
  // longest chords of a long chain mostly meet a contour, though: in a fan over 66 and 81 points
  // (abdomen-ct label 2) 1 522 of the first 1 533 did, and one over 22 and 7 found its ledge
  // with the eighth cap it tried. Both searches examine as many (polishing runs only on the few
  // fans that stray; abdomen-ct's 43 pieces took no longer).
  const bool longestFirst = search == LedgeSearch::Strays;
  constexpr std::size_t kChordsExamined = 4000, kCapsTried = 8;
  std::size_t examined = 0, tried = 0;
  bool filled = false;
  const std::size_t longest = std::max(runs[0].size(), runs[1].size());
  for (std::size_t step = 0; step + 2 < longest && !filled; ++step) {
    const std::size_t gap = longestFirst ? longest - 1 - step : 2 + step;
    for (std::size_t r = 0; r < 2 && !filled; ++r) {
      const std::vector<PointId>& run = runs[r];
      for (std::size_t a = 0; a + gap < run.size() && !filled; ++a) {
        if (examined++ >= kChordsExamined || tried >= kCapsTried) {
          inOverhang_ = false;
          return false;
        }
        const std::size_t b = a + gap;
        bool own = false, other = false;
        {
          const bool ex = exists(run[a], run[b]);
          const bool cr = !ex && chordRegions(run[a], run[b], k, own, other);
          // A ledge is in its own slice's region and outside the other's; a stray fan may also
          // be over a bay of its slice that the other slice covers (a ceiling).
          if (ex || !cr || own == other || (!own && search == LedgeSearch::Folds)) continue;
        }
        const std::vector<PointId> ledge(run.begin() + static_cast<long>(a),
                                         run.begin() + static_cast<long>(b) + 1);
        // Nothing of the other slice may stand under (or over) the ledge.
        const int otherSlice = cloud_[run[a]].slice == k ? k + 1 : k;
        bool covers = false;
        if (auto it = contoursBySlice_.find(otherSlice); it != contoursBySlice_.end())
          for (std::uint32_t c : it->second)
            for (PointId v = cloud_.contourStart[c]; v < cloud_.contourStart[c + 1] && !covers; ++v)
              covers = insideGrid(cloud_, cloud_[v].grid, ledge);
        if (covers) continue;
        auto cap = earClip(cloud_, ledge);
        if (!cap) continue;
        ++tried;
        const int capSlice = cloud_[run[a]].slice;
        if (crossesSlab(*cap, k) || crossesSlab(*cap, capSlice == k ? k - 1 : k + 1) ||
            !guard_.tryAdd(*cap))
          continue;
        const std::size_t before = out.size(), polyBefore = polylines.size();
        out.insert(out.end(), cap->begin(), cap->end());
        std::vector<PointId> rest(run.begin(), run.begin() + static_cast<long>(a) + 1);
        rest.insert(rest.end(), run.begin() + static_cast<long>(b), run.end());
        rest.insert(rest.end(), runs[1 - r].begin(), runs[1 - r].end());
        const std::size_t restFrom = out.size();
        if (fillHole(rest, k, out, polylines, branched) &&
            (search == LedgeSearch::Folds ||
             2.0 * strayArea(std::span<const Triangle>(out).subspan(restFrom), k) < strayBefore)) {
          polylines.push_back(ledge);
          filled = true;
        } else {
          guard_.remove(std::span<const Triangle>(out).subspan(before));
          out.resize(before);
          polylines.resize(polyBefore);
        }
      }
    }
  }
  inOverhang_ = false;
  return filled;
}

/// A bay of one slice that the other covers, with a notch of that other slice at its mouth
/// (abdomen-ct label 2, slices 9-10: 79 points of slice 9 round the bay, 8 of slice 10 across
/// its mouth). The truth there is the covering slice's underside, which marching cubes puts half
/// a slice off; every strip tiling of the hole is a fan from the mouth over the bay (it stood
/// 6.56 mm from marching cubes), and no ledge can be cut off it: each chord of the long chain
/// meets the mouth's contour or has the notch's points under it. So the hole is triangulated
/// as a whole, over its own points (minAreaTriangulation), by least weighted area:
/// - a flat triangle (three points of one slice) is used only where, at its centroid, one of
///   the two slices has bone and the other has none (a ceiling or floor over the other's empty
///   space, or a ledge's cap), facing away from that bone: in index space +k over bone on slice
///   k, -k under bone on slice k + 1 (counter-clockwise in (i, j) faces +k). Any other flat
///   triangle is a wall in the bone, a lid over nothing or a fold;
/// - a sloped triangle that strays, or that turns against the hole in the slice plane (a fold
///   in projection, though maybe not in space), counts four times its area: used only where
///   nothing else fits;
/// - a triangle that crosses the slice pair (or, flat, the neighbouring pair on its side) is
///   ruled out, and the triangulation made again, up to eight times; once none does, of two
///   tiles crossing each other one is.
/// The centroid decides, as for strays: a flat triangle at the rim of a ceiling mostly has a
/// contour point of the other slice under part of it (refusing those, as the ledge search does,
/// left most of abdomen-ct label 2's fans as they were).
/// Kept when its stray area is under half the fan's, as every re-fill of the polish is. Only
/// polishing calls it, on a stray fan no ledge mends (inside a saddle, once per side of each
/// bridge tried): each search is O(n^3) in the hole's points, up to 160.
bool Sewer::fillTerrain(const std::vector<PointId>& loop, int k, std::vector<Triangle>& out,
                        double strayBefore) {
  const auto tiles = terrainTiles(loop, k);
  if (!tiles || !(2.0 * strayArea(*tiles, k) < strayBefore) || !guard_.tryAdd(*tiles)) return false;
  out.insert(out.end(), tiles->begin(), tiles->end());
  return true;
}

std::optional<std::vector<Triangle>> Sewer::terrainTiles(const std::vector<PointId>& loop, int k) {
  constexpr std::size_t kMostPoints = 160;  // 0.68 M candidate triangles
  constexpr int kSearches = 8;
  constexpr double kStrayCost = 4.0;
  constexpr double kNever = std::numeric_limits<double>::infinity();
  const std::size_t n = loop.size();
  if (n < 3 || n > kMostPoints) return std::nullopt;
  std::vector<Vec2> projected;
  projected.reserve(n);
  for (PointId v : loop) projected.push_back(cloud_[v].grid);
  const double loopArea = signedArea(projected);
  const int turn = loopArea > 0 ? 1 : loopArea < 0 ? -1 : 0;
  const auto flat = [&](const Triangle& t) {
    const auto [lo, hi] = sliceRange(cloud_, t);
    return lo == hi;
  };
  // What each candidate is, found once (the searches differ only in what is ruled out):
  // 0 not yet looked at, 1 plain, 2 priced kStrayCost times, 3 never used.
  std::vector<std::uint8_t> kind(n * n * n, 0);
  const auto at = [n](std::size_t i, std::size_t m, std::size_t j) { return (i * n + m) * n + j; };
  const auto classify = [&](std::size_t i, std::size_t m, std::size_t j) -> std::uint8_t {
    const Triangle t{loop[i], loop[m], loop[j]};
    const int o = orient2d(cloud_[t[0]].grid, cloud_[t[1]].grid, cloud_[t[2]].grid);
    if (!flat(t)) return (turn != 0 && o == -turn) || strays(t, k) ? 2 : 1;
    const Vec2 centroid = gridCentroid(cloud_, t);
    const bool below = insideSlice(centroid, k), above = insideSlice(centroid, k + 1);
    if (below == above) return 3;
    return o == (below ? 1 : -1) ? 1 : 3;
  };
  const auto weight = [&](std::size_t i, std::size_t m, std::size_t j) {
    std::uint8_t& c = kind[at(i, m, j)];
    if (c == 0) c = classify(i, m, j);
    if (c == 3) return kNever;
    const Vec3 &a = positions_[loop[i]], &b = positions_[loop[m]], &d = positions_[loop[j]];
    const double area = 0.5 * (b - a).cross(d - a).norm();
    return c == 2 ? kStrayCost * area : area;
  };
  // Loop positions of each tile (the search names corners by position; a point the loop visits
  // twice is at two).
  std::unordered_map<PointId, std::vector<std::size_t>> positionsOf;
  for (std::size_t i = 0; i < n; ++i) positionsOf[loop[i]].push_back(i);
  const auto ruleOut = [&](const Triangle& t) {
    for (std::size_t i : positionsOf[t[0]])
      for (std::size_t m : positionsOf[t[1]])
        for (std::size_t j : positionsOf[t[2]])
          if (i < m && m < j) kind[at(i, m, j)] = 3;
  };
  // A flat triangle on slice k or k + 1 also meets the slice pair on its other side.
  const auto unfit = [&](const Triangle& t) {
    const std::vector<Triangle> one{t};
    if (crossesSlab(one, k)) return true;
    if (!flat(t)) return false;
    return crossesSlab(one, cloud_[t[0]].slice == k ? k - 1 : k + 1);
  };
  const auto edgeExists = [&](PointId a, PointId b) { return exists(a, b); };
  for (int search = 0; search < kSearches; ++search) {
    work_.stopIfCancelled();
    auto tiles = minAreaTriangulation(cloud_, loop, edgeExists, weight);
    if (!tiles) return std::nullopt;
    bool ruled = false;
    for (const Triangle& t : *tiles)
      if (unfit(t)) {
        ruleOut(t);
        ruled = true;
      }
    // Of two tiles that cross each other, the sloped one (a flat one here is honest), or the
    // larger; looked for only once no tile crosses the soup: those crossings mostly go with
    // the tiles ruled out (on abdomen-ct label 2, ruling these out as well left a third more
    // stray area, and the fan).
    if (!ruled)
      for (const auto& [x, y] : selfIntersectingPairs(positions_, *tiles)) {
        const Triangle &tx = (*tiles)[x], &ty = (*tiles)[y];
        const bool first = flat(tx) != flat(ty) ? !flat(tx) : gridArea(tx) >= gridArea(ty);
        ruleOut(first ? tx : ty);
        ruled = true;
      }
    if (!ruled) return tiles;
  }
  return std::nullopt;
}

/// A stray fan's hole whose chains meet their partners in another order. The strip rule pairs
/// a lower chain with an upper one monotonically, so where slice k's contour passes two features
/// in one order and slice k + 1's passes them in the other, one feature is fanned across the
/// other's bone. On 001's sacrum with --tolerance 0.43 (slices 159-160) a notch empty on both
/// slices opens downwards on slice 159 and upwards on slice 160: slice 159's chain goes round
/// the notch, then round the block of bone beside it, and slice 160's round the block first;
/// the notch was fanned across the block and across the bone under it (5.67 mm from marching
/// cubes). Here the walls come first: runs of slice k's points along the loop that stay within
/// kWallReach of one chain of slice k + 1 while their nearest place on it moves forward, each
/// tiled as a strip with the stretch of that chain it runs along (longest first, none sharing a
/// loop position). On a loop of two chains the walls must meet the upper chain in another order
/// than the lower chain's (in the same order the strip rule's tiling is the walls' already).
/// What they leave, the loop walked with each wall's stretches replaced by its end rungs, is
/// tiled as terrains. A wall met out of order gives the fill a handle: the tunnel that the two
/// slices' bone makes round the notch. The fill is kept on the polish's terms (most of the stray
/// area gone, no crossing), and only if its border is the loop and no point of it is pinched.
/// Tried on a stray fan's two-chain hole after the terrain, and on every polish re-fill's loop
/// of more chains (its own hole, with a neighbour, or a region) that the seam rules do not fill
/// honestly enough to keep. (A wall's nearest places may fall back by a quarter segment, noise
/// where both chains are straight, and move on by up to kMostStep segments.)
bool Sewer::fillWalls(const std::vector<PointId>& loop, int k, std::vector<Triangle>& out,
                      double strayBefore) {
  constexpr double kWallReach = 2.0;  // grid units: a wall stands within two voxels
  constexpr double kMostStep = 3.0;   // upper segments passed between two lower points of a wall
  constexpr std::size_t kMostPoints = 2000;
  const std::size_t n = loop.size();
  if (n < 4 || n > kMostPoints || std::any_of(loop.begin(), loop.end(), [&](PointId v) {
        return cloud_[v].slice != k && cloud_[v].slice != k + 1;
      }))
    return false;
  const auto upperAt = [&](std::size_t p) { return cloud_[loop[p % n]].slice != k; };
  // The upper chains: each run of slice k + 1 positions, reversed (so that it runs the way the
  // lower chains run), as loop positions.
  const std::size_t start = runStart(cloud_, loop);
  if (start == n) return false;  // one slice only
  std::vector<std::vector<std::size_t>> chains;
  std::size_t lowerRuns = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t p = (start + i) % n;
    const bool first = i == 0 || upperAt(p) != upperAt(p + n - 1);
    if (!upperAt(p)) {
      lowerRuns += first;
      continue;
    }
    if (first) chains.emplace_back();
    chains.back().push_back(p);
  }
  for (auto& chain : chains) std::reverse(chain.begin(), chain.end());
  // Where each lower position meets the upper chains: the nearest place on one (chain, segment
  // index plus fraction) and how far away.
  struct Place {
    std::size_t chain = 0;
    double along = 0.0, reach = HUGE_VAL;
  };
  std::vector<Place> place(n);
  for (std::size_t p = 0; p < n; ++p) {
    if (upperAt(p)) continue;
    const Vec2 q = cloud_[loop[p]].grid;
    for (std::size_t c = 0; c < chains.size(); ++c)
      for (std::size_t j = 0; j + 1 < chains[c].size(); ++j) {
        const Vec2 a = cloud_[loop[chains[c][j]]].grid;
        const Vec2 ab = cloud_[loop[chains[c][j + 1]]].grid - a;
        const double length2 = ab.squaredNorm();
        const double t = length2 > 0.0 ? std::clamp((q - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
        if (const double d = (a + t * ab - q).norm(); d < place[p].reach)
          place[p] = {c, static_cast<double>(j) + t, d};
      }
  }
  struct Wall {
    std::size_t p0, length, chain, j0, j1;  // loop positions p0 .. p0 + length - 1 along
  };                                        // chains[chain][j0 .. j1]
  std::vector<Wall> walls;
  for (std::size_t i = 0; i < n;) {
    const std::size_t p = (start + i) % n;
    if (upperAt(p) || place[p].reach > kWallReach) {
      ++i;
      continue;
    }
    std::size_t e = i;
    for (;;) {
      const std::size_t a = (start + e) % n, b = (start + e + 1) % n;
      if (e + 1 >= n || upperAt(b) || place[b].reach > kWallReach ||
          place[b].chain != place[a].chain || place[b].along < place[a].along - 0.25 ||
          place[b].along - place[a].along > kMostStep)
        break;
      ++e;
    }
    const std::size_t last = (start + e) % n;
    const auto j0 = static_cast<std::size_t>(std::lround(place[p].along));
    const auto j1 = static_cast<std::size_t>(std::lround(place[last].along));
    if (e > i && j1 > j0) walls.push_back({p, e - i + 1, place[p].chain, j0, j1});
    i = e + 1;
  }
  std::stable_sort(walls.begin(), walls.end(), [](const Wall& a, const Wall& b) {
    return a.length + a.j1 - a.j0 > b.length + b.j1 - b.j0;
  });
  std::vector<Wall> kept;
  for (const Wall& w : walls)
    if (std::none_of(kept.begin(), kept.end(), [&](const Wall& o) {
          return w.chain == o.chain && !(w.j1 < o.j0 || o.j1 < w.j0);
        }))
      kept.push_back(w);  // (lower stretches of two walls never share a position)
  if (kept.empty()) return false;
  if (lowerRuns == 1 && chains.size() == 1) {
    const auto rank = [&](const Wall& w) { return (w.p0 + n - start) % n; };
    std::sort(kept.begin(), kept.end(),
              [&](const Wall& a, const Wall& b) { return rank(a) < rank(b); });
    bool outOfOrder = false;
    for (std::size_t w = 1; w < kept.size(); ++w) outOfOrder |= kept[w].j0 < kept[w - 1].j0;
    if (!outOfOrder) return false;
  }

  // Each strip and terrain goes into the guard and the running fill as it is made, so that what
  // follows goes round it and uses none of its edges; all of it leaves both again on a failure.
  std::vector<Triangle> fill;
  std::vector<Triangle> running = pending_ ? *pending_ : std::vector<Triangle>{};
  struct Restore {
    const std::vector<Triangle>*& pending;
    const std::vector<Triangle>* before;
    ~Restore() { pending = before; }
  } restore{pending_, pending_};
  pending_ = &running;
  const auto add = [&](const std::vector<Triangle>& tiles) {
    if (!guard_.tryAdd(tiles)) return false;
    fill.insert(fill.end(), tiles.begin(), tiles.end());
    running.insert(running.end(), tiles.begin(), tiles.end());
    return true;
  };
  const auto fail = [&] {
    guard_.remove(fill);
    return false;
  };
  auto existsFn = [this](PointId a, PointId b) { return exists(a, b); };
  // What the walls leave is the loop walked with each wall's two stretches replaced by its end
  // rungs: from a wall's first lower position to its first upper point, which is the stretch's
  // last loop position, and from the stretch's first loop position to the wall's last lower one.
  constexpr std::size_t kNoPosition = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> jump(n, kNoPosition);
  for (const Wall& w : kept) {
    std::vector<PointId> l, u;
    for (std::size_t i = 0; i < w.length; ++i) l.push_back(loop[(w.p0 + i) % n]);
    for (std::size_t j = w.j0; j <= w.j1; ++j) u.push_back(loop[chains[w.chain][j]]);
    const auto strip =
        tileChains(cloud_, l, u, existsFn, options_.maxOptimalStripCells, slabCost(k, l, u, true));
    if (!strip || !add(*strip)) return fail();
    jump[w.p0] = chains[w.chain][w.j0];
    jump[chains[w.chain][w.j1]] = (w.p0 + w.length - 1) % n;
  }
  // Every position but the inner ones of the walls' stretches is on one loop of the rest.
  std::vector<char> walked(n, 0);
  for (const Wall& w : kept) {
    for (std::size_t i = 1; i + 1 < w.length; ++i) walked[(w.p0 + i) % n] = 1;
    for (std::size_t j = w.j0 + 1; j < w.j1; ++j) walked[chains[w.chain][j]] = 1;
  }
  for (std::size_t first = 0; first < n; ++first) {
    if (walked[first]) continue;
    std::vector<PointId> rest;
    std::size_t p = first;
    do {
      walked[p] = 1;
      rest.push_back(loop[p]);
      p = jump[p] != kNoPosition ? jump[p] : (p + 1) % n;
    } while (p != first && !walked[p]);
    if (p != first) return fail();  // (cannot happen: the walk is a permutation)
    if (rest.size() < 3) continue;  // two points: a wall's rung on the loop itself
    const auto tiles = terrainTiles(rest, k);
    if (!tiles || !add(*tiles)) return fail();
  }
  pending_ = restore.before;  // the whole fill checked against the running fill it joins
  if (!loopRuns(loop, boundaryHalfEdges(fill)) || crossesSlab(fill, k) ||
      !pinchesOnly(nonManifoldVertices(fill)) || !(2.0 * strayArea(fill, k) < strayBefore))
    return fail();
  out.insert(out.end(), fill.begin(), fill.end());
  return true;
}

bool Sewer::fillJob(const std::vector<PointId>& loop, int k, std::vector<Triangle>& tris,
                    std::vector<std::vector<PointId>>& polylines, bool& branched) {
  pending_ = &tris;
  resetFillBudgets();
  const bool filled = fillHole(loop, k, tris, polylines, branched);
  pending_ = nullptr;
  return filled;
}

bool Sewer::fillHole(const std::vector<PointId>& loop, int k, std::vector<Triangle>& out,
                     std::vector<std::vector<PointId>>& polylines, bool& branched) {
  work_.stopIfCancelled();
  if (!fillBudgetsLeft() || loop.empty()) return false;
  // A saddle's search backtracks: a sub-hole met under one choice of bridges comes again under
  // another (on abdomen-dicom's vertebra a job made 2 000 fill calls on 354 distinct loops). A
  // fill's outcome is a function of its loop (from where it starts: ties between bridges and
  // which side is tiled first go by loop position), the flags below, the soup (fixed within a
  // job) and the running fill's triangles near it, so a repeat of a failure fails again. It is
  // charged the fill calls the first attempt made, so the fill budget runs out where it did,
  // and its crossing tests; a repeat could have made a few more or fewer (cached soup counts,
  // early exits), so where a job's test budget binds the outcome may differ. On 001, 002 and
  // abdomen-ct the meshes are the same: only the time is saved.
  std::vector<PointId> key = fillKey(loop);
  if (auto it = failedFills_.find(key); it != failedFills_.end()) {
    fillBudget_ -= std::min(fillBudget_, it->second.fills);
    crossTests_ += it->second.tests;
    return false;
  }
  const std::size_t fillsBefore = fillBudget_, testsBefore = crossTests_;
  const bool filled = fillHoleOnce(loop, k, out, polylines, branched);
  // A failure the budgets cut short is not the loop's own.
  if (!filled && fillBudgetsLeft())
    failedFills_.emplace(std::move(key),
                         FailedFill{fillsBefore - fillBudget_, crossTests_ - testsBefore});
  return filled;
}

std::vector<PointId> Sewer::fillKey(const std::vector<PointId>& loop) const {
  // The loop as given, then the state that changes what a fill tries: strictness, the sides of
  // a bridge under a bar, a ledge's rest, the polish, an outer saddle comparing bridges, the
  // first level (the only one looking for ledges that fold).
  std::vector<PointId> key(loop);
  key.push_back((strict_ ? 1u : 0u) | (underBar_ ? 2u : 0u) | (inOverhang_ ? 4u : 0u) |
                (polishing_ ? 8u : 0u) | (comparingBridges_ ? 16u : 0u) |
                (fillDepth_ == 0 ? 32u : 0u));
  // Every triangle a fill tries has its corners on the loop, so lies in the loop's box: only the
  // running fill's triangles whose boxes meet it can cross one or share its edges.
  if (pending_) {
    Eigen::AlignedBox3d reach;
    for (PointId p : loop) reach.extend(positions_[p]);
    std::vector<Triangle> near;
    for (const Triangle& t : *pending_)
      if (reach.intersects(boxOf(t))) near.push_back(t);
    std::sort(near.begin(), near.end());
    for (const Triangle& t : near) key.insert(key.end(), t.begin(), t.end());
  }
  return key;
}

bool Sewer::fillHoleOnce(const std::vector<PointId>& loop, int k, std::vector<Triangle>& out,
                         std::vector<std::vector<PointId>>& polylines, bool& branched) {
  --fillBudget_;
  if (fillDepth_ == 0) soupCrossings_.clear();
  struct Depth {
    int& depth;
    explicit Depth(int& d) : depth(++d) {}
    ~Depth() { --depth; }
  } depth(fillDepth_);
  const std::vector<std::vector<PointId>> runs = sliceRuns(cloud_, loop);
  if (runs.size() < 2) return false;
  auto existsFn = [this](PointId a, PointId b) { return exists(a, b); };
  if (runs.size() == 2) {
    const bool firstLower = cloud_[runs[0][0]].slice == k;
    const std::vector<PointId>& lower = runs[firstLower ? 0 : 1];
    std::vector<PointId> upper(runs[firstLower ? 1 : 0].rbegin(), runs[firstLower ? 1 : 0].rend());
    // The least-area tiling among those crossing nothing in the slab; on the second attempt
    // the one crossing the fewest.
    auto tiles = tileChains(cloud_, lower, upper, existsFn, options_.maxOptimalStripCells,
                            slabCost(k, lower, upper, strict_));
    if (!tiles) tiles = tileChains(cloud_, lower, upper, existsFn, options_.maxOptimalStripCells);
    if (tiles && crossesSlab(*tiles, k)) {
      // The least-area tiling folds through a neighbour: try the paper's greedy rule.
      auto greedy = tileChains(cloud_, lower, upper, existsFn, 1);
      if (greedy && !crossesSlab(*greedy, k))
        tiles = std::move(greedy);
      else if (fillOverhang(loop, k, out, polylines, branched, LedgeSearch::Folds))
        return true;
      else if (strict_)
        return false;
      else
        ++result_.counts.crossingFills;
    }
    if (!tiles) return false;
    // A fan over empty space or bone (a lobe of one slice reaching past the other's contour,
    // or a bay of one slice the other covers, tiled to a point or two across): the lobe or bay
    // capped flat instead, if that takes most of the stray area away. While polishing, and
    // beside a bridge under a bar (fillOverhang); while polishing only, failing a ledge, the
    // hole as one terrain (fillTerrain), or as walls met out of order (fillWalls).
    if ((polishing_ || (underBar_ && strategy_.ledges)) && !inOverhang_) {
      if (const double stray = strayArea(*tiles, k); stray > kStrayArea) {
        if (fillOverhang(loop, k, out, polylines, branched, LedgeSearch::Strays, stray))
          return true;
        if (polishing_ && (fillTerrain(loop, k, out, stray) || fillWalls(loop, k, out, stray))) {
          polylines.push_back(lower);
          polylines.push_back(std::move(upper));
          return true;
        }
      }
    }
    if (!guard_.tryAdd(*tiles)) return false;
    out.insert(out.end(), tiles->begin(), tiles->end());
    polylines.push_back(lower);
    polylines.push_back(std::move(upper));
    return true;
  }
  // A branching saddle: bridge two chains on one slice, preferring chains of different contours
  // (the gap between two branches lies outside the bone; a chord of one contour may not).
  branched = true;
  const std::size_t n = loop.size();
  std::vector<int> runOf(n);
  std::unordered_map<PointId, std::size_t> pos;
  {
    const std::size_t start = runStart(cloud_, loop);  // (three runs or more here)
    int r = -1;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t at = (start + i) % n;
      if (i == 0 || cloud_[loop[at]].slice != cloud_[loop[(at + n - 1) % n]].slice) ++r;
      runOf[at] = r;
    }
  }
  // Each bridge: its length (ranked), its two loop positions, and whether it is a chord of one
  // contour found in the cleft (a bridge under a bar, below).
  std::vector<std::tuple<double, std::size_t, std::size_t, bool>> bridges;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const PointId a = loop[i], b = loop[j];
      if (runOf[i] == runOf[j] || cloud_[a].slice != cloud_[b].slice || a == b) continue;
      if (exists(a, b)) continue;
      double d = distanceMm(cloud_, a, b);
      if (cloud_[a].contour == cloud_[b].contour) d += kSameContour;
      bridges.emplace_back(d, i, j, false);
    }
  // The closest bridges in the cleft first (bridgeInCleft), then the closest others; the first
  // whose two strips cross nothing wins. The cleft test runs on the closest few only: it walks
  // both slices' contours.
  //
  // Chords of one contour come after those joining two: a chord of one contour may leave its
  // region. One in the cleft does not, though: it runs inside its own slice's region and
  // outside the other's, under (or over) a bar of bone that joins two branches on one slice
  // only. When too few chords joining two contours lie in the cleft, the closest chords of one
  // contour are examined too, and those in the cleft (flagged: a bridge under a bar) go before
  // every bridge outside it. On abdomen-ct label 2 a bar of slice 5 joins two contours of slice
  // 4 over empty space; every chord between those two cuts across the empty corner the bar goes
  // round (up to 11.5 mm from marching cubes), while a chord across the bar lies under the bar.
  const std::size_t kBridgesTried = bridgesTried_;
  {
    constexpr double kOutside = 1e12;
    const std::size_t limit = std::min(bridges.size(), 8 * kBridgesTried);
    std::partial_sort(bridges.begin(), bridges.begin() + static_cast<long>(limit), bridges.end());
    std::size_t examined = 0, inCleft = 0;
    auto examine = [&](std::size_t end) {
      for (; examined < end && inCleft < kBridgesTried; ++examined) {
        auto& [d, bi, bj, underBar] = bridges[examined];
        if (!strategy_.regionTests) {
          ++inCleft;
        } else if (bridgeInCleft(loop[bi], loop[bj], k)) {
          ++inCleft;
          underBar = d >= kSameContour;
        } else {
          d += kOutside;
        }
      }
    };
    examine(limit);
    if (strategy_.regionTests && inCleft < kBridgesTried) {
      // The closest chords of one contour not yet examined, next.
      const auto rest = bridges.begin() + static_cast<long>(examined);
      const auto sameEnd = std::partition(
          rest, bridges.end(), [](const auto& b) { return std::get<0>(b) >= kSameContour; });
      const std::size_t more =
          std::min(static_cast<std::size_t>(sameEnd - rest), 8 * kBridgesTried);
      std::partial_sort(rest, rest + static_cast<long>(more), sameEnd);
      examine(examined + more);
    }
    std::stable_sort(bridges.begin(), bridges.begin() + static_cast<long>(examined));
  }
  // Strict: the first bridge whose two strips cross nothing wins. Otherwise every bridge is
  // tried and the one whose strips cross the fewest triangles of the slab (and each other) is
  // kept: the first one that closes may fold through a whole branch.
  auto tryBridge = [&](std::size_t c) {
    const auto [d, bi, bj, underBar] = bridges[c];
    const std::vector<PointId> first(loop.begin() + static_cast<long>(bi),
                                     loop.begin() + static_cast<long>(bj) + 1);
    std::vector<PointId> second(loop.begin() + static_cast<long>(bj), loop.end());
    second.insert(second.end(), loop.begin(), loop.begin() + static_cast<long>(bi) + 1);
    const bool was = underBar_;
    underBar_ = underBar;
    const bool filled = fillHole(first, k, out, polylines, branched) &&
                        fillHole(second, k, out, polylines, branched);
    underBar_ = was;
    return filled;
  };
  const std::size_t before = out.size();
  const std::size_t polyBefore = polylines.size();
  auto undo = [&] {
    guard_.remove(std::span<const Triangle>(out).subspan(before));
    out.resize(before);
    polylines.resize(polyBefore);
  };
  const std::size_t tried = std::min((strict_ ? 1 : 2) * kBridgesTried, bridges.size());
  // The search over bridges is exponential in the saddle's nesting: only the outermost saddle
  // of a fill compares its bridges, nested ones take the first that closes.
  if (strict_ || comparingBridges_) {
    // A chord of one contour in the cleft (see above) closes the saddle under its ledge, but the
    // strips from the rest of the ledge to the other slice may stand over empty space instead
    // (a bar curving round a hole, abdomen-ct label 6). So it is kept only when its strips stray
    // less (strayArea) than those of the first bridge joining two contours that fills.
    auto underBar = [&](std::size_t c) { return std::get<3>(bridges[c]); };
    for (std::size_t c = 0; c < tried; ++c) {
      const std::size_t fillsBefore = result_.counts.crossingFills;
      if (!tryBridge(c)) {
        undo();
        continue;
      }
      if (!underBar(c)) return true;
      const double stray = strayArea(std::span<const Triangle>(out).subspan(before), k);
      const std::vector<Triangle> kept(out.begin() + static_cast<long>(before), out.end());
      const std::vector<std::vector<PointId>> keptPolylines(
          polylines.begin() + static_cast<long>(polyBefore), polylines.end());
      const std::size_t keptFills = result_.counts.crossingFills;
      undo();
      result_.counts.crossingFills = fillsBefore;  // the other bridge's trial, on its own
      for (std::size_t o = c + 1; o < tried; ++o) {
        if (underBar(o)) continue;
        if (tryBridge(o)) {
          if (strayArea(std::span<const Triangle>(out).subspan(before), k) <= stray) return true;
          undo();
          break;
        }
        undo();
      }
      // The bridge under the bar, as it was filled: the soup and the guard are as they were
      // then, so its triangles go back in as they were accepted.
      const bool added = guard_.tryAdd(kept);
      assert(added && "a fill accepted before is refused on the same soup");
      if (!added) return false;
      out.insert(out.end(), kept.begin(), kept.end());
      polylines.insert(polylines.end(), keptPolylines.begin(), keptPolylines.end());
      result_.counts.crossingFills = keptFills;
      return true;
    }
    return false;
  }
  comparingBridges_ = true;
  std::optional<std::size_t> best;
  std::size_t bestCrossings = 0;
  const std::size_t crossingFills = result_.counts.crossingFills;
  for (std::size_t c = 0; c < tried; ++c) {
    if (tryBridge(c)) {
      const std::size_t crossings = countCrossings(
          std::vector<Triangle>(out.begin() + static_cast<long>(before), out.end()), k);
      if (!best || crossings < bestCrossings) {
        best = c;
        bestCrossings = crossings;
      }
    }
    undo();
    result_.counts.crossingFills = crossingFills;  // trials are not fills
    if (best && bestCrossings == 0) break;
  }
  // The kept bridge is re-run the way it was tried (nested saddles first come).
  const bool filled = best && tryBridge(*best);
  if (!filled) undo();  // a replay cut short (the fill budget) leaves nothing behind
  comparingBridges_ = false;
  return filled;
}

/// Stray fans, after the fact. A seam, ring or branch whose strips stand wide over empty space or
/// bone (strayArea: a lobe of one slice past the other's contour, tiled as a fan to a point or two
/// across; or a bay that one slice has and the other covers) is re-filled with the lobe or bay
/// capped flat over its own points (fillOverhang, longest ledges first; failing any ledge, the
/// whole hole as a terrain, fillTerrain, or as walls met out of order with terrains between
/// them, fillWalls), and the re-fill is kept when it takes at least half
/// the stray area away; a fan no re-fill of its own hole mends is
/// re-filled together with a neighbouring step of its slice pair, on the same terms, and failing
/// that with the region round it on its slice pair (walls in the bone counted with the strays;
/// walls and stray triangles apart from the fan taken too, a handle for each piece of them).
/// Marching cubes closes such a lobe flat half a slice off; the fan stood up to several millimetres
/// from it (pelvis 001 label 1, 002 label 1). It runs on a clean soup, one hole at a time, so a
/// re-fill changes nothing outside its hole: the same boundary loop, its crossings
/// checked against the slice pair and, for the cap, the neighbouring pair; and the whole polish is
/// undone should the final check find a crossing. During the sewing itself the same caps started
/// cascades (a cap changes which half-edges later fills may use), so they wait until here; only the
/// sides of a bridge under a bar, where the bar's underside is the surface, get them at once.
void Sewer::polishStrayFans() {
  const SewingResult saved = result_;
  const std::size_t steps = result_.steps.size();
  // The steps replaced: their triangles leave the guard and the index at once, the soup at the
  // end (one compaction; until then every step's range stays valid).
  std::vector<char> drop(result_.soup.size(), 0);
  std::vector<char> used(steps, 0);  // a step replaced (alone or with a neighbour)
  std::size_t replaced = 0;
  polishing_ = true;
  strict_ = true;
  const auto stripped = [](SewKind kind) {  // the steps whose strips the polish re-fills
    return kind == SewKind::Seam || kind == SewKind::Branch || kind == SewKind::Ring;
  };
  // The slice pair (k, k + 1) a step's triangles span, if they span one: a seam's, ring's or
  // branch's own, a fallback loop's when all its corners lie on two neighbouring slices.
  auto pairOf = [&](std::size_t s) -> std::optional<int> {
    const SewStep& step = result_.steps[s];
    if (step.end == step.begin) return std::nullopt;
    if (stripped(step.kind)) return step.slice;
    if (step.kind != SewKind::Fallback) return std::nullopt;
    int lo = std::numeric_limits<int>::max(), hi = std::numeric_limits<int>::min();
    for (std::size_t t = step.begin; t < step.end; ++t)
      for (PointId v : result_.soup.triangles[t]) {
        lo = std::min(lo, cloud_[v].slice);
        hi = std::max(hi, cloud_[v].slice);
      }
    return hi == lo + 1 ? std::optional<int>(lo) : std::nullopt;
  };
  // Re-fills the hole that the soup's triangles @p taken leave on slice pair @p k (or, for a
  // step whose boundary is not one walk, its job's loop @p jobLoop); kept when @p measure of the
  // re-fill is under half of theirs. The new step takes step @p primary's place in the tree.
  using Measure = std::function<double(std::span<const Triangle>)>;
  auto refill = [&](const std::vector<std::size_t>& taken, std::size_t primary, int k,
                    const std::vector<PointId>* jobLoop, const Measure& measure,
                    bool joinLoops = false, std::size_t seedPieces = 0) {
    std::vector<Triangle> old;
    old.reserve(taken.size());
    for (std::size_t t : taken) old.push_back(result_.soup.triangles[t]);
    // The re-fill keeps the boundary's orientation (the reverse is refused by the guard: the
    // neighbours hold those half-edges).
    std::optional<std::vector<PointId>> loop = boundaryLoop(old);
    // A saddle's loop may walk a slit both ways (a rung joining an island to the rim): the
    // step's boundary is then two loops with no walk of their own, and the job's loop is used
    // when the step's boundary is still exactly it.
    if (!loop && jobLoop && loopRuns(*jobLoop, boundaryHalfEdges(old))) loop = *jobLoop;
    // A region with two or more boundary loops (a fan, and round it walls in the bone whose
    // contours are the fan's true partners) is one hole once the others are joined to the first,
    // each by its shortest rung to the loop so far, walked both ways, as a ring's two contours
    // are (planSlab). Abdomen-ct label 5's worst fan had three loops (6.24 mm from marching
    // cubes; 6.00 re-filled).
    // What is taken out must have the topology of what goes in, one piece of surface that is a
    // disk with a hole for each loop past the first (connected, Euler characteristic 2 - loops; a
    // disk or an annulus mostly), and so must the re-fill: two disks apart replaced by one
    // annulus add a handle to the surface (002 label 13 went from a sphere to a torus), and a
    // disk put in for a disk with a handle takes one away (abdomen-ct label 1), changes nothing
    // in the CT asked for. The one exception is a region that took @p seedPieces pieces apart
    // from the fan (region: walls facing into the pair, and stray triangles of the pair, within
    // the fan's extent, with what connects to them): each seed triangle stands, at its
    // centroid, where both slices have bone or neither, so it is no more the surface than the
    // fan is, and the fan (one piece) and they (each planar: Euler characteristic
    // 2 x pieces - loops in all) are re-filled as one piece, with a handle more on the surface
    // for each seed piece. Pelvis 001's sacrum with --tolerance 0.43 went from -20 to -22 so,
    // towards the -24 of its full-resolution mesh, and its area from 51 465 to 49 280 mm²
    // (47 543 at full resolution). A step's own hole with one loop is the job's, taken as it is.
    // The re-fill's own topology is checked only when joining: elsewhere walls met out of order
    // (fillWalls) may give it a handle, the tunnel the two slices' bone makes, and are kept when
    // they take most of the stray area away (the sacrum's last two, -22 to -24).
    const bool own = taken.size() == result_.steps[primary].end - result_.steps[primary].begin;
    const long euler = eulerCharacteristic(old);  // 1 for a disk, 0 for an annulus
    std::optional<std::vector<std::vector<PointId>>> loops;
    // A region whose boundary touches itself at a point (two of its fans meet there): its loops
    // are walked as if each such pinch were cut apart into its fans, and the pinch counts as the
    // points the cut would add (the sacrum of 001 at half the spacing, slices 159-160: a cap
    // flat into the bone and the fan over it meet at one point).
    std::size_t extraFans = 0;
    std::vector<PointId> pinches;
    if (!loop && joinLoops)
      if (std::optional<PinchedLoops> cut = pinchedBoundaryLoops(old)) {
        loops = std::move(cut->loops);
        extraFans = cut->extraFans;
        pinches = std::move(cut->pinches);
      }
    const bool joining =
        !loop && loops && (loops->size() >= 2 || extraFans > 0) && loops->size() <= kJoinedLoops;
    const long boundaries = loop ? 1 : loops ? static_cast<long>(loops->size()) : 0;
    long parts = 1;
    if (joining) {
      const std::vector<std::size_t> component = componentLabels(old.size(), buildEdgeTable(old));
      parts = static_cast<long>(*std::max_element(component.begin(), component.end())) + 1;
    }
    // Only the pieces the seeds started (one loop in all, parts is 1: no seed piece allowed).
    if (parts != 1 + static_cast<long>(seedPieces)) return false;
    if ((!own || joining) &&
        !(boundaries >= 1 && euler + static_cast<long>(extraFans) == 2 * parts - boundaries))
      return false;
    // (The re-fill, below, must have Euler characteristic 2 - loops when joining.)
    // No rung starts or ends on a pinch (keyhole): the re-fill must meet it fan by fan as the
    // region did, and the soup round it is checked to be one fan after (below).
    if (joining) {
      std::vector<PointId> joined = (*loops)[0];
      bool ok = true;
      for (std::size_t i = 1; i < loops->size() && ok; ++i)
        ok = keyhole(joined, (*loops)[i], false, true);
      if (ok) loop = std::move(joined);
    }
    if (!loop) return false;
    // Every corner of what is taken must be on the loop: the re-fill's triangles are made of the
    // loop's points alone, and a contour point inside the hole would leave the mesh.
    {
      std::vector<PointId> onLoop = *loop, corners;
      for (const Triangle& t : old) corners.insert(corners.end(), t.begin(), t.end());
      std::sort(onLoop.begin(), onLoop.end());
      std::sort(corners.begin(), corners.end());
      corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
      if (!std::includes(onLoop.begin(), onLoop.end(), corners.begin(), corners.end()))
        return false;
    }
    const double before = measure(old);
    std::vector<char> isTaken(result_.soup.size(), 0);
    for (std::size_t t : taken) isTaken[t] = 1;
    // Out of the guard and of every slice pair's index they are in (a flat triangle on a slice
    // is in both pairs of that slice) while the re-fill is tried.
    guard_.remove(old);
    std::map<int, std::vector<BoxGrid::Item>> indexBefore;
    for (const int pair : {k - 1, k, k + 1})
      if (auto it = slabIndex_.find(pair); it != slabIndex_.end()) {
        indexBefore[pair] = it->second;
        std::erase_if(it->second, [&](const BoxGrid::Item& u) {
          return u.second < isTaken.size() && isTaken[u.second];
        });
      }
    std::vector<Triangle> fill;
    std::vector<std::vector<PointId>> polylines;
    bool branched = false;
    pinchesAllowed_ = pinches;
    bool filled = fillJob(*loop, k, fill, polylines, branched);
    // A loop of more than two chains that the seam rules fill with a stray fan again: its walls
    // first (fillWalls), the rest as terrains.
    if (!(filled && 2.0 * measure(fill) < before) && sliceRuns(cloud_, *loop).size() > 2) {
      if (filled) guard_.remove(fill);
      fill.clear();
      polylines.clear();
      filled = fillWalls(*loop, k, fill, before);
      branched = filled;
      if (filled) polylines.push_back(*loop);
    }
    pinchesAllowed_.clear();
    // At a pinch the re-fill's fans must close the soup's round it into one: the rest of the
    // soup's triangles there with the re-fill's are one fan.
    auto pinchesClosed = [&] {
      if (pinches.empty()) return true;
      auto atPinch = [&](const Triangle& t) {
        for (PointId v : t)
          if (std::binary_search(pinches.begin(), pinches.end(), v)) return true;
        return false;
      };
      std::vector<Triangle> around;
      for (std::size_t t = 0; t < result_.soup.size(); ++t)
        if (!(t < drop.size() && drop[t]) && !isTaken[t] && atPinch(result_.soup.triangles[t]))
          around.push_back(result_.soup.triangles[t]);
      for (const Triangle& t : fill)
        if (atPinch(t)) around.push_back(t);
      for (PointId v : nonManifoldVertices(around))
        if (std::binary_search(pinches.begin(), pinches.end(), v)) return false;
      return true;
    };
    // The re-fill's border must be the loop, less the slits it walks both ways (a joining rung):
    // anything else would change what the rest of the soup is sewn to.
    if (!filled || 2.0 * measure(fill) >= before || !loopRuns(*loop, boundaryHalfEdges(fill)) ||
        (joining && eulerCharacteristic(fill) != 2 - boundaries - static_cast<long>(extraFans)) ||
        !pinchesClosed()) {
      if (filled) guard_.remove(fill);
      guard_.tryAdd(old);  // nothing else changed: its half-edges are free again
      for (auto& [pair, index] : indexBefore) slabIndex_[pair] = std::move(index);
      return false;
    }
    for (std::size_t t : taken) {
      drop[t] = 1;
      used[result_.soup.step[t]] = 1;  // a step partly taken is not taken again whole
    }
    const SewStep original = result_.steps[primary];
    const SewKind kind = branched                         ? SewKind::Branch
                         : original.kind == SewKind::Ring ? SewKind::Ring
                                                          : SewKind::Seam;
    addStep(kind, original.node, original.patches, k, fill, std::move(polylines), original.widthMm);
    ++replaced;
    return true;
  };
  auto trianglesOf = [&](std::initializer_list<std::size_t> group) {
    std::vector<std::size_t> taken;
    for (std::size_t s : group)
      for (std::size_t t = result_.steps[s].begin; t < result_.steps[s].end; ++t)
        taken.push_back(t);
    return taken;
  };
  // The steps on the same slice pair that share an edge with step @p s. Where the hierarchy
  // split one hole in two, the stray fan's hole alone may have no honest tiling and the two
  // holes together one (a fan of abdomen-ct label 1: 5.94 mm from marching cubes before,
  // 5.51 after).
  auto neighbours = [&](std::size_t s, int k) {
    std::set<std::pair<PointId, PointId>> edges;
    for (std::size_t t = result_.steps[s].begin; t < result_.steps[s].end; ++t)
      for (int e = 0; e < 3; ++e) {
        const Triangle& tri = result_.soup.triangles[t];
        edges.insert(std::minmax(tri[e], tri[(e + 1) % 3]));
      }
    std::vector<std::size_t> found;
    for (std::size_t o = 0; o < steps; ++o) {
      if (o == s || used[o] || pairOf(o) != k) continue;
      bool shares = false;
      for (std::size_t t = result_.steps[o].begin; t < result_.steps[o].end && !shares; ++t)
        for (int e = 0; e < 3 && !shares; ++e) {
          const Triangle& tri = result_.soup.triangles[t];
          shares = edges.count(std::minmax(tri[e], tri[(e + 1) % 3])) > 0;
        }
      if (shares) found.push_back(o);
    }
    return found;
  };
  // A flat triangle on slice j with bone on both slices beside it (j - 1 and j + 1) at its
  // centroid is a wall inside the bone, as a stray rung triangle is.
  auto buried = [&](const Triangle& t) {
    const int j = cloud_[t[0]].slice;
    if (cloud_[t[1]].slice != j || cloud_[t[2]].slice != j) return false;
    const Vec2 c = gridCentroid(cloud_, t);
    return insideSlice(c, j - 1) && insideSlice(c, j) && insideSlice(c, j + 1);
  };
  // A flat triangle on slice k or k + 1 that faces into the slice pair, with bone on both
  // slices at its centroid: a wall between the two slices' bone (the cap of a lobe of slice k
  // under bone on slice k + 1, or the reverse). Index space: counter-clockwise faces +k.
  auto facesBone = [&](const Triangle& t, int k) {
    const int j = cloud_[t[0]].slice;
    if (cloud_[t[1]].slice != j || cloud_[t[2]].slice != j || (j != k && j != k + 1)) return false;
    const int o = orient2d(cloud_[t[0]].grid, cloud_[t[1]].grid, cloud_[t[2]].grid);
    if (o == 0 || (j + o != k && j + o != k + 1)) return false;
    const Vec2 c = gridCentroid(cloud_, t);
    return insideSlice(c, j) && insideSlice(c, j + o);
  };
  // The fan and what lies round it on its slice pair, when neither its hole nor it with a
  // neighbour has an honest tiling: every triangle of the pair (or flat on one of its slices and
  // a wall in the bone) whose centroid lies within the fan's extent, as far as they connect to
  // the fan; and, connected to the fan or not, the seeds there, walls facing into the pair
  // (facesBone) and stray triangles of the pair, with what connects to them (seedPieces counts
  // the pieces so taken apart from the fan). There the fan's true partner may lie in a hole
  // apart from it: on abdomen-ct label 4 the top of slice 35 was capped flat under slice 36's
  // bone (29 points, tiled with slice pair 34-35 only) while slice 36's rim over it was fanned
  // to a chain of slice 35 further down (5.40 mm from marching cubes; 3.85 re-filled); on label
  // 5 slice 88's rim round bone both slices have was fanned to an island of slice 87 a voxel
  // wide, and slice 87's contour there to one point of slice 88 (6.03 mm; 4.91 re-filled).
  std::size_t seedPieces = 0;
  auto region = [&](std::size_t s, int k) {
    seedPieces = 0;
    Vec2 lo(HUGE_VAL, HUGE_VAL), hi(-HUGE_VAL, -HUGE_VAL);
    for (std::size_t t = result_.steps[s].begin; t < result_.steps[s].end; ++t)
      for (PointId v : result_.soup.triangles[t]) {
        lo = lo.cwiseMin(cloud_[v].grid);
        hi = hi.cwiseMax(cloud_[v].grid);
      }
    std::vector<char> candidate(drop.size(), 0), seed(drop.size(), 0);
    for (std::size_t t = 0; t < drop.size(); ++t) {
      if (drop[t]) continue;
      const Triangle& tri = result_.soup.triangles[t];
      const auto [a, b] = sliceRange(cloud_, tri);
      if (a < k || b > k + 1) continue;
      const Vec2 c = gridCentroid(cloud_, tri);
      if (!(c.x() >= lo.x() && c.x() <= hi.x() && c.y() >= lo.y() && c.y() <= hi.y())) continue;
      // Flat ones only where they are walls in the bone: a cap that closes a ledge or a bay
      // belongs to the surface, on whichever side of its slice that lies.
      const bool wall = a == b && facesBone(tri, k);
      if (a == b && !wall && !buried(tri)) continue;
      candidate[t] = 1;
      seed[t] = wall || (a != b && strays(tri, k));
    }
    std::map<std::pair<PointId, PointId>, std::vector<std::size_t>> byEdge;
    for (std::size_t t = 0; t < drop.size(); ++t)
      if (candidate[t])
        for (int e = 0; e < 3; ++e) {
          const Triangle& tri = result_.soup.triangles[t];
          byEdge[std::minmax(tri[e], tri[(e + 1) % 3])].push_back(t);
        }
    std::vector<std::size_t> taken, stack;
    for (std::size_t t = result_.steps[s].begin; t < result_.steps[s].end; ++t) {
      candidate[t] = 0;
      taken.push_back(t);
      stack.push_back(t);
    }
    auto grow = [&] {
      while (!stack.empty()) {
        const Triangle tri = result_.soup.triangles[stack.back()];
        stack.pop_back();
        for (int e = 0; e < 3; ++e)
          if (auto it = byEdge.find(std::minmax(tri[e], tri[(e + 1) % 3])); it != byEdge.end())
            for (std::size_t u : it->second)
              if (candidate[u]) {
                candidate[u] = 0;
                taken.push_back(u);
                stack.push_back(u);
              }
      }
    };
    grow();
    for (std::size_t t = 0; t < seed.size(); ++t)
      if (seed[t] && candidate[t]) {
        candidate[t] = 0;
        taken.push_back(t);
        stack.push_back(t);
        grow();
        ++seedPieces;
      }
    return taken;
  };
  for (std::size_t s = 0; s < steps; ++s) {
    if (used[s]) continue;
    const SewStep& step = result_.steps[s];
    if (!stripped(step.kind)) continue;
    const std::optional<int> k = pairOf(s);
    if (!k) continue;
    const std::vector<Triangle> old(result_.soup.triangles.begin() + static_cast<long>(step.begin),
                                    result_.soup.triangles.begin() + static_cast<long>(step.end));
    const Measure stray = [&](std::span<const Triangle> tris) { return strayArea(tris, *k); };
    if (strayArea(old, *k) <= kStrayArea) continue;
    const auto job = stepLoops_.find(s);
    if (refill(trianglesOf({s}), s, *k, job != stepLoops_.end() ? &job->second : nullptr, stray))
      continue;
    bool mended = false;
    for (std::size_t o : neighbours(s, *k))
      if ((mended = refill(trianglesOf({s, o}), s, *k, nullptr, stray))) break;
    if (mended) continue;
    const Measure dishonest = [&](std::span<const Triangle> tris) {
      double area = strayArea(tris, *k);
      for (const Triangle& t : tris)
        if (buried(t) || facesBone(t, *k)) area += gridArea(t);
      return area;
    };
    const std::vector<std::size_t> around = region(s, *k);
    refill(around, s, *k, nullptr, dishonest, true, seedPieces);
  }
  polishing_ = false;
  if (replaced == 0) return;
  const std::size_t appended = result_.soup.size() - drop.size();
  drop.resize(result_.soup.size(), 0);
  dropTriangles(drop, false);  // the re-fills took the old triangles out of the guard
  // The rest of the soup was free of crossings; only pairs with a re-filled triangle can cross.
  if (!selfIntersectingPairs(positions_, result_.soup.triangles, result_.soup.size() - appended)
           .empty()) {
    result_ = saved;
    ++soupRevision_;
    guard_ = HalfEdgeGuard{};
    guard_.tryAdd(result_.soup.triangles);
    rebuildSlabIndex();
    return;
  }
  result_.counts.polishedFans = replaced;
}

void Sewer::runJob(const Job& job) {
  work_.stopIfCancelled();
  std::vector<Triangle> tris;
  std::vector<std::vector<PointId>> polylines;
  SewKind kind = job.kind;
  if (job.kind == SewKind::Seam || job.kind == SewKind::Ring) {
    bool branched = false;
    strict_ = true;
    bool filled = fillJob(job.loop, job.slice, tris, polylines, branched);
    if (!filled) {
      // No crossing-free tiling: close the gap anyway (a hole is worse), and count it.
      strict_ = false;
      tris.clear();
      polylines.clear();
      filled = fillJob(job.loop, job.slice, tris, polylines, branched);
    }
    if (!filled) {
      // Past the work limit no fill was tried: the loop is the fallback's, not a refusal.
      if (!work_.spent()) ++result_.counts.rejectedFills;
      return;
    }
    if (branched) kind = SewKind::Branch;
    stepLoops_[result_.steps.size()] = job.loop;
  } else {  // Cap
    auto tiles = earClip(cloud_, job.loop);
    if (!tiles || !guard_.tryAdd(*tiles)) {
      ++result_.counts.rejectedFills;
      return;
    }
    tris = std::move(*tiles);
    polylines = {job.loop};
  }
  addStep(kind, job.node, job.patches, job.slice, tris, std::move(polylines), job.widthMm);
}

void Sewer::runFallback() {
  work_.stopIfCancelled();
  // Boundary half-edges of the soup, reversed: the loops the closing triangles must use. The
  // guard holds exactly the soup's half-edges.
  std::map<PointId, std::vector<PointId>> out;
  for (const Triangle& t : result_.soup.triangles)
    for (int e = 0; e < 3; ++e) {
      const PointId a = t[e], b = t[(e + 1) % 3];
      if (!guard_.has(b, a)) out[b].push_back(a);
    }
  std::vector<std::vector<PointId>> loops;
  for (auto& [start, targets] : out)
    while (!targets.empty()) {
      std::vector<PointId> loop{start};
      PointId at = targets.back();
      targets.pop_back();
      while (at != start && loop.size() <= cloud_.size()) {
        loop.push_back(at);
        auto& next = out[at];
        if (next.empty()) break;
        const PointId to = next.back();
        next.pop_back();
        at = to;
      }
      if (at == start)
        loops.push_back(std::move(loop));
      else
        ++result_.counts.openLoops;
    }
  // A loop over two neighbouring slices whose projection on the slice plane is a simple polygon
  // is closed as a terrain over that polygon (ear clipping in grid projection): no two of its
  // triangles overlap in projection, so none cross each other. That is the ceiling over a cavity
  // of one slice that the next slice roofs, where the least-area triangulation below lays strips
  // from side to side (the long-bone phantom's epiphysis). Bone islands in the cavity leave flat
  // loops of the other orientation inside it, on one of its two slices: they are the terrain's
  // holes, keyholed in (a bridge walked both ways that crosses no loop), not capped under it.
  // A terrain that cannot join every island inside it, be clipped, or pass the guard is not
  // used: the loop and its islands are closed one by one as below.
  struct Shape {
    int lo = 0, hi = 0;  // slice range
    double area = 0.0;   // signed, grid units
    bool simple = false;
  };
  std::vector<Shape> shapes(loops.size());
  for (std::size_t i = 0; i < loops.size(); ++i) {
    Shape& sh = shapes[i];
    sh.lo = sh.hi = cloud_[loops[i][0]].slice;
    std::vector<Vec2> q;
    q.reserve(loops[i].size());
    for (PointId v : loops[i]) {
      sh.lo = std::min(sh.lo, cloud_[v].slice);
      sh.hi = std::max(sh.hi, cloud_[v].slice);
      q.push_back(cloud_[v].grid);
    }
    sh.area = signedArea(q);
    sh.simple = sh.hi - sh.lo <= 1 && projectionSimple(cloud_, loops[i]);
  }
  const auto edgeExists = [this](PointId a, PointId b) { return exists(a, b); };
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> islandOf(loops.size(), kNone);    // the terrain it is a hole of
  std::vector<std::vector<PointId>> keyholed(loops.size());  // a terrain with its holes joined
  for (std::size_t i = 0; i < loops.size(); ++i) {
    const Shape& t = shapes[i];
    if (t.hi != t.lo + 1 || !t.simple || loops[i].size() > 4 * options_.maxFallbackLoopVertices)
      continue;
    keyholed[i] = loops[i];
    for (std::size_t j = 0; j < loops.size() && !keyholed[i].empty(); ++j) {
      const Shape& h = shapes[j];
      if (j == i || islandOf[j] != kNone || h.lo != h.hi || (h.lo != t.lo && h.lo != t.hi) ||
          h.area * t.area >= 0.0 || !h.simple ||
          !strictlyInsideGrid(cloud_, cloud_[loops[j][0]].grid, loops[i]))
        continue;
      if (keyholeInto(keyholed[i], loops[j], loops, t.area > 0 ? 1 : -1)) {
        islandOf[j] = i;
      } else {
        keyholed[i].clear();  // an island it cannot hold
        for (std::size_t& of : islandOf)
          if (of == i) of = kNone;
      }
    }
  }
  // With the seam fallback (SewingStrategy), a loop over two neighbouring slices that is no
  // terrain is tried with the seam rules first (fillHole: strips of least area that cross
  // nothing, saddles bridged in the cleft), as a job
  // of the hierarchy would have been: the hierarchy leaves such a loop where a job's fill was
  // refused, or where no job's hole traced it, and the fills made since may let it close. Its
  // step is then a seam (or a branch), which the stray-fan polish may re-fill like any other.
  // The least-area triangulation below crosses what it meets, and the repair rounds must undo
  // it (on abdomen-ct label 1 they could not in the first two strategies).
  auto seamFill = [&](const std::vector<PointId>& loop, int k) {
    std::vector<Triangle> tris;
    std::vector<std::vector<PointId>> polylines;
    bool branched = false;
    strict_ = true;
    if (!fillJob(loop, k, tris, polylines, branched)) return false;
    ++result_.counts.fallbackLoops;
    stepLoops_[result_.steps.size()] = loop;
    addStep(branched ? SewKind::Branch : SewKind::Seam, kRootNode, {-1, -1}, k, tris,
            std::move(polylines), 0.0);
    return true;
  };
  std::vector<char> terrainAdded(loops.size(), 0);
  for (std::size_t i = 0; i < loops.size(); ++i) {
    if (keyholed[i].empty()) continue;
    auto tiles = earClip(cloud_, keyholed[i], edgeExists);
    if (!tiles || !guard_.tryAdd(*tiles)) continue;
    terrainAdded[i] = 1;
    ++result_.counts.fallbackLoops;
    addStep(SewKind::Fallback, kRootNode, {-1, -1}, -1, *tiles, {keyholed[i]}, 0.0);
  }
  for (std::size_t i = 0; i < loops.size(); ++i) {
    if (terrainAdded[i] || (islandOf[i] != kNone && terrainAdded[islandOf[i]])) continue;
    const std::vector<PointId>& loop = loops[i];
    const bool planar = shapes[i].lo == shapes[i].hi;
    std::optional<std::vector<Triangle>> tiles;
    bool added = false;
    if (planar) {
      tiles = earClip(cloud_, loop);
      added = tiles && guard_.tryAdd(*tiles);
    }
    if (!added && shapes[i].hi == shapes[i].lo + 1) {
      seamFallbackMet_ = true;
      if (strategy_.seamFallback && seamFill(loop, shapes[i].lo)) continue;
    }
    if (!added && loop.size() <= options_.maxFallbackLoopVertices) {
      tiles = minAreaTriangulation(cloud_, loop, edgeExists);
      added = tiles && guard_.tryAdd(*tiles);
    }
    if (!added) {
      ++result_.counts.openLoops;
      result_.counts.openLoopVertices += loop.size();
      continue;
    }
    ++result_.counts.fallbackLoops;
    addStep(SewKind::Fallback, kRootNode, {-1, -1}, planar ? cloud_[loop[0]].slice : -1, *tiles,
            {loop}, 0.0);
  }
}

bool Sewer::keyholeInto(std::vector<PointId>& loop, const std::vector<PointId>& hole,
                        const std::vector<std::vector<PointId>>& loops, int sign) const {
  // Whether direction @p to from point @p at (with neighbours @p before, @p after along a
  // boundary that has the region on its left for sign +1) points into the region.
  auto intoRegion = [sign](const Vec2& before, const Vec2& at, const Vec2& after, const Vec2& to) {
    const bool convex = sign * orient(before, at, after) > 0;
    const bool left1 = sign * orient(before, at, to) > 0, left2 = sign * orient(at, after, to) > 0;
    return convex ? left1 && left2 : left1 || left2;
  };
  // The shortest bridges from the hole to the loop: the first that leaves both into the region
  // between them and whose projection meets no edge of any loop.
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  pairs.reserve(loop.size() * hole.size());
  for (std::size_t a = 0; a < loop.size(); ++a)
    for (std::size_t b = 0; b < hole.size(); ++b)
      pairs.emplace_back((cloud_[loop[a]].grid - cloud_[hole[b]].grid).squaredNorm(), a, b);
  const std::size_t tried = std::min<std::size_t>(64, pairs.size());
  std::partial_sort(pairs.begin(), pairs.begin() + static_cast<long>(tried), pairs.end());
  const std::size_t n = loop.size(), m = hole.size();
  for (std::size_t t = 0; t < tried; ++t) {
    const auto [d, a, b] = pairs[t];
    if (exists(loop[a], hole[b])) continue;  // an edge of the surface already
    const Vec2 &p = cloud_[loop[a]].grid, &q = cloud_[hole[b]].grid;
    if (!intoRegion(cloud_[loop[(a + n - 1) % n]].grid, p, cloud_[loop[(a + 1) % n]].grid, q) ||
        !intoRegion(cloud_[hole[(b + m - 1) % m]].grid, q, cloud_[hole[(b + 1) % m]].grid, p))
      continue;
    bool clear = true;
    auto check = [&](const std::vector<PointId>& l) {
      for (std::size_t e = 0; e < l.size() && clear; ++e) {
        const Vec2 &c = cloud_[l[e]].grid, &f = cloud_[l[(e + 1) % l.size()]].grid;
        if (c == p || c == q || f == p || f == q) continue;  // edges at the bridge's ends
        clear = !segmentsCross(p, q, c, f);
      }
    };
    check(loop);  // with the holes joined so far
    for (const std::vector<PointId>& l : loops) check(l);
    if (!clear) continue;
    std::vector<PointId> inserted;
    for (std::size_t j = 0; j <= m; ++j) inserted.push_back(hole[(b + j) % m]);
    inserted.push_back(loop[a]);
    loop.insert(loop.begin() + static_cast<long>(a) + 1, inserted.begin(), inserted.end());
    return true;
  }
  return false;
}

bool Sewer::keyhole(std::vector<PointId>& loop, const std::vector<PointId>& other,
                    bool chordIfNoRung, bool simplePointsOnly) const {
  double best = std::numeric_limits<double>::infinity(), bestChord = best;
  std::size_t at = 0, from = 0, chordAt = 0, chordFrom = 0;
  // The points the two loops walk twice between them: one loop's bridge ends and pinches, and
  // the pinches they share.
  std::vector<PointId> twice;
  if (simplePointsOnly) {
    std::vector<PointId> sorted = loop;
    sorted.insert(sorted.end(), other.begin(), other.end());
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t i = 1; i < sorted.size(); ++i)
      if (sorted[i] == sorted[i - 1] && (twice.empty() || twice.back() != sorted[i]))
        twice.push_back(sorted[i]);
  }
  for (std::size_t i = 0; i < loop.size(); ++i) {
    if (std::binary_search(twice.begin(), twice.end(), loop[i])) continue;
    for (std::size_t j = 0; j < other.size(); ++j) {
      if (std::binary_search(twice.begin(), twice.end(), other[j])) continue;
      const double d = distanceMm(cloud_, loop[i], other[j]);
      if (cloud_[loop[i]].slice != cloud_[other[j]].slice) {
        if (d < best) {
          best = d;
          at = i;
          from = j;
        }
      } else if (d < bestChord) {
        bestChord = d;
        chordAt = i;
        chordFrom = j;
      }
    }
  }
  if (!std::isfinite(best)) {
    if (!chordIfNoRung || !std::isfinite(bestChord)) return false;
    at = chordAt;
    from = chordFrom;
  }
  std::vector<PointId> inserted;
  for (std::size_t j = 0; j <= other.size(); ++j)
    inserted.push_back(other[(from + j) % other.size()]);
  inserted.push_back(loop[at]);
  loop.insert(loop.begin() + static_cast<long>(at) + 1, inserted.begin(), inserted.end());
  return true;
}

void Sewer::dropTriangles(const std::vector<char>& drop, bool inGuard) {
  TriangleSoup kept;
  std::size_t at = 0;
  for (std::size_t s = 0; s < result_.steps.size(); ++s) {
    SewStep& step = result_.steps[s];
    const std::size_t begin = kept.size();
    for (; at < step.end; ++at) {
      if (drop[at]) {
        if (inGuard) guard_.remove(std::span<const Triangle>(&result_.soup.triangles[at], 1));
        --result_.counts.trianglesByKind[static_cast<std::size_t>(step.kind)];
        continue;
      }
      kept.add(result_.soup.triangles[at], result_.soup.cone[at], result_.soup.step[at]);
    }
    step.begin = begin;
    step.end = kept.size();
  }
  result_.soup = std::move(kept);
  ++soupRevision_;
  rebuildSlabIndex();
}

std::size_t Sewer::dropOpenFlatPieces() {
  // A piece of surface connected to the rest only through vertices, lying in one slice plane and
  // open along its border (a cap over a contour whose other side nothing could close, most
  // often a three- or four-point contour): it bounds no volume, and left in it makes the mesh
  // open. It goes, as a contour with no partner on either side is left out.
  const std::vector<Triangle>& tris = result_.soup.triangles;
  EdgeTable built;
  std::vector<std::size_t> labelled;
  const Topology* known = currentTopology();
  if (!known) {
    built = buildEdgeTable(tris);
    labelled = componentLabels(tris.size(), built);
  }
  const EdgeTable& table = known ? known->table : built;
  const std::vector<std::size_t>& piece = known ? known->component : labelled;
  const std::size_t pieces = piece.empty() ? 0 : *std::max_element(piece.begin(), piece.end()) + 1;
  std::vector<char> open(pieces, 0), bent(pieces, 0);
  std::vector<std::size_t> boundary(pieces, 0);
  for (std::size_t g = 0; g < table.edgeCount(); ++g)
    if (table.edge(g).size() == 1) {
      open[piece[table.edge(g)[0].triangle]] = 1;
      ++boundary[piece[table.edge(g)[0].triangle]];
    }
  for (std::size_t t = 0; t < tris.size(); ++t)
    if (const auto [lo, hi] = sliceRange(cloud_, tris[t]); hi > lo) bent[piece[t]] = 1;
  std::vector<char> drop(tris.size(), 0);
  for (std::size_t t = 0; t < tris.size(); ++t) drop[t] = open[piece[t]] && !bent[piece[t]];
  std::size_t left = 0;
  for (std::size_t c = 0; c < pieces; ++c) {
    result_.counts.flatPiecesDropped += open[c] && !bent[c];
    if (!open[c] || bent[c]) left += boundary[c];
  }
  if (std::find(drop.begin(), drop.end(), 1) != drop.end()) dropTriangles(drop);
  return left;
}

/// Takes out the flat triangles with an edge passing through a point of an open loop of their
/// slice. Returns whether any went.
bool Sewer::dropTJunctions() {
  const std::vector<Triangle>& tris = result_.soup.triangles;
  const EdgeTable table = buildEdgeTable(tris);
  std::set<PointId> open;  // the ends of the boundary edges
  for (std::size_t g = 0; g < table.edgeCount(); ++g)
    if (const auto uses = table.edge(g); uses.size() == 1) open.insert({uses[0].lo, uses[0].hi});
  if (open.empty()) return false;
  std::vector<char> drop(tris.size(), 0);
  bool any = false;
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const auto [lo, hi] = sliceRange(cloud_, tris[t]);
    if (lo != hi) continue;
    for (int e = 0; e < 3 && !drop[t]; ++e) {
      const PointId a = tris[t][e], b = tris[t][(e + 1) % 3];
      if (!open.count(a) || !open.count(b)) continue;
      const Vec2 &pa = cloud_[a].grid, &pb = cloud_[b].grid;
      for (PointId p : open) {
        const Vec2& pp = cloud_[p].grid;
        if (p == a || p == b || cloud_[p].slice != lo || orient(pa, pb, pp) != 0) continue;
        if ((pp - pa).dot(pb - pa) > 0 && (pp - pb).dot(pa - pb) > 0) {
          drop[t] = 1;
          any = true;
          break;
        }
      }
    }
  }
  if (any) dropTriangles(drop);
  return any;
}

void Sewer::restoreBest() {
  result_ = std::move(*best_);
  ++soupRevision_;
  guard_ = HalfEdgeGuard{};
  guardInStep_ = guard_.tryAdd(result_.soup.triangles);
  rebuildSlabIndex();
}

void Sewer::rebuildSlabIndex() {
  slabIndex_.clear();
  for (std::size_t t = 0; t < result_.soup.size(); ++t) registerTriangle(t);
}

void Sewer::joinWholeContours(int k, std::vector<std::vector<PointId>>& open,
                              std::vector<std::vector<PointId>>& whole) {
  // A whole contour with no triangle on this side lies under the region it must be sewn to: a
  // hole that faces it, or whole contours of the other slice. Each is joined to its partner by
  // a keyhole (a bridge walked both ways, at the closest pair of points), the way a polygon
  // with holes is made simple; the joined loop is then tiled like any hole, saddles included.
  // Whole contours facing nothing are capped.
  auto sliceOf = [&](const std::vector<PointId>& loop) { return cloud_[loop[0]].slice; };
  // A whole contour over which the other slice has no bone ends the stack there: it is capped.
  // Tested against the other slice's contours, not against the holes: a hole's loop mixes both
  // slices, and its projection can enclose a contour it has nothing to do with (a branch that
  // starts beside the hole), which a keyhole would then fan across.
  {
    std::vector<std::vector<PointId>> facingSomething;
    for (std::vector<PointId>& contour : whole) {
      const int other = sliceOf(contour) == k ? k + 1 : k;
      if (!strategy_.regionTests || facedContour(contour, other))
        facingSomething.push_back(std::move(contour));
      else
        caps_.push_back({SewKind::Cap, kRootNode, 0.0, sliceOf(contour), contour, {-1, -1}});
    }
    whole = std::move(facingSomething);
  }
  // First the plain rings: a whole contour facing exactly one whole contour that faces only it,
  // and neither facing any other contour of the other slice (one tiled already, whose hole is
  // open here). A contour that also faces such a contour is a branch: joined to the ring, the
  // hole would stay apart from it, and the two would be sewn as separate shells (abdomen-ct
  // label 3: the end of a thin spur overlaps the body's contour on the next slice by a voxel,
  // and paired with the spur's own contour there alone it made a second component).
  {
    // Whether @p contour faces no contour of the other slice but @p partner.
    auto facesOnly = [&](const std::vector<PointId>& contour, const std::vector<PointId>& partner) {
      return !facedContour(contour, sliceOf(partner), cloud_[partner[0]].contour);
    };
    std::vector<std::vector<std::size_t>> facing(whole.size());
    for (std::size_t a = 0; a < whole.size(); ++a)
      for (std::size_t b = 0; b < whole.size(); ++b)
        if (sliceOf(whole[a]) != sliceOf(whole[b]) && overlap(cloud_, whole[a], whole[b]))
          facing[a].push_back(b);
    std::vector<char> joined(whole.size(), 0);
    std::vector<std::vector<PointId>> rest;
    for (std::size_t a = 0; a < whole.size(); ++a) {
      if (joined[a] || facing[a].size() != 1) continue;
      const std::size_t b = facing[a][0];
      if (joined[b] || facing[b].size() != 1) continue;
      if (strategy_.regionTests &&
          (!facesOnly(whole[a], whole[b]) || !facesOnly(whole[b], whole[a])))
        continue;
      std::vector<PointId> loop = whole[b];
      keyhole(loop, whole[a], true);
      open.push_back(std::move(loop));
      joined[a] = joined[b] = 1;
    }
    for (std::size_t a = 0; a < whole.size(); ++a)
      if (!joined[a]) rest.push_back(std::move(whole[a]));
    whole = std::move(rest);
  }
  // Paired where a vertex of one lies inside the other; then two whole contours of the two
  // slices whose regions overlap each other (interiorsOverlap: two bars crossing, once
  // simplified) and nothing else, a ring. Before, both were capped on either side, flat
  // slivers: abdomen-ct at half its spacing (--tolerance 1.5) had a piece with no triangle left.
  // Any crossing counted in the first pass, with the keyholes it makes between a contour and a
  // hole, left abdomen-ct label 6 there with 3 crossing pairs after every strategy; as rings
  // only, it is valid and 4.52 mm from marching cubes (7.74 before).
  for (const bool rings : {false, true}) {
    // In the second pass also two whole contours of the two slices that overlap each other and
    // nothing else (no hole's loop crossing either, no other whole contour of the other slice);
    // a hole is joined by overlap only.
    const auto overlapsOnly = [&](const std::vector<PointId>& a, const std::vector<PointId>& b) {
      if (!interiorsOverlap(cloud_, a, b)) return false;
      for (const std::vector<PointId>& loop : open)
        if (edgesCrossProperly(cloud_, a, loop) || edgesCrossProperly(cloud_, b, loop))
          return false;
      for (const std::vector<PointId>& c : whole) {
        if (&c == &a || &c == &b) continue;
        if ((sliceOf(c) != sliceOf(a) && interiorsOverlap(cloud_, a, c)) ||
            (sliceOf(c) != sliceOf(b) && interiorsOverlap(cloud_, b, c)))
          return false;
      }
      return true;
    };
    const auto wholeFaces = [&](const std::vector<PointId>& a, const std::vector<PointId>& b) {
      return overlap(cloud_, a, b) || (rings && overlapsOnly(a, b));
    };
    // The first pass left no pair that overlaps: a second is needed only for contours of both
    // slices left whole.
    if (rings && std::none_of(whole.begin(), whole.end(),
                              [&](const auto& c) { return sliceOf(c) != sliceOf(whole.front()); }))
      break;
    bool changed = true;
    while (changed && !whole.empty()) {
      changed = false;
      for (std::size_t w = 0; w < whole.size() && !changed; ++w) {
        for (std::vector<PointId>& loop : open)
          if (overlap(cloud_, whole[w], loop)) {
            keyhole(loop, whole[w], true);
            whole.erase(whole.begin() + static_cast<long>(w));
            changed = true;
            break;
          }
        if (changed) break;
        for (std::size_t u = 0; u < whole.size(); ++u)
          if (sliceOf(whole[u]) != sliceOf(whole[w]) && wholeFaces(whole[w], whole[u])) {
            std::vector<PointId> loop = whole[u];
            keyhole(loop, whole[w], true);
            open.push_back(std::move(loop));
            whole.erase(whole.begin() + static_cast<long>(std::max(u, w)));
            whole.erase(whole.begin() + static_cast<long>(std::min(u, w)));
            changed = true;
            break;
          }
      }
    }
  }
  for (const std::vector<PointId>& contour : whole)
    caps_.push_back({SewKind::Cap, kRootNode, 0.0, sliceOf(contour), contour, {-1, -1}});
}

/// Islands: components of the soup besides the largest. The piece is one solid (its voxels
/// connect through faces between slices), so an island was capped on a side where the other
/// slice has bone: its contour W starts a branch over a contour C that the patches had already
/// tiled to another contour. For each such cap, the cap and the slice-pair triangles on C near W
/// are flagged in @p drop; the re-traced hole then holds C's chain with W whole inside it, and
/// W is keyholed in and tiled as a branch. Returns the merges flagged (caps, or with
/// @p overlaps the overlaps found below when no cap is).
std::size_t Sewer::mergeIslands(const std::vector<std::pair<int, int>>& slices,
                                const std::vector<std::size_t>& component, std::vector<char>& drop,
                                bool overlaps) const {
  const std::vector<Triangle>& tris = result_.soup.triangles;
  if (tris.empty()) return 0;
  // Labels are 0 .. components - 1; the largest is the first of the most triangles.
  std::vector<std::size_t> sizes(*std::max_element(component.begin(), component.end()) + 1, 0);
  for (std::size_t c : component) ++sizes[c];
  if (sizes.size() < 2) return 0;
  const auto largest =
      static_cast<std::size_t>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  // The island contours with a cap, and the slice each cap faces.
  std::map<std::uint32_t, std::set<int>> facing;  // contour -> slices its triangles reach
  std::set<std::uint32_t> capped;
  for (std::size_t t = 0; t < tris.size(); ++t) {
    if (component[t] == largest) continue;
    const auto [lo, hi] = slices[t];
    for (PointId v : tris[t]) {
      const std::uint32_t c = cloud_[v].contour;
      if (lo == hi)
        capped.insert(c);
      else
        facing[c].insert(cloud_[v].slice == lo ? hi : lo);
    }
  }
  std::size_t merged = 0;
  // Drops the strips of slab @p slab at contour @p d within the box of island contour @p c.
  auto dropFacing = [&](std::uint32_t c, std::uint32_t d, int slab) {
    const std::vector<PointId> w = contourIds(c);
    Vec2 lo = cloud_[w[0]].grid, hi = lo;
    for (PointId v : w) lo = lo.cwiseMin(cloud_[v].grid), hi = hi.cwiseMax(cloud_[v].grid);
    lo.array() -= 1.5;
    hi.array() += 1.5;
    for (std::size_t t = 0; t < tris.size(); ++t) {
      const auto [tlo, thi] = slices[t];
      if (tlo == thi || tlo != slab) continue;
      for (PointId v : tris[t]) {
        const Vec2& g = cloud_[v].grid;
        if (cloud_[v].contour == d && g.x() >= lo.x() && g.y() >= lo.y() && g.x() <= hi.x() &&
            g.y() <= hi.y())
          drop[t] = 1;
      }
    }
  };
  for (std::uint32_t c : capped) {
    const PointId first = cloud_.contourStart[c];
    const int s = cloud_[first].slice;
    const std::set<int>& reached = facing[c];
    if (reached.size() != 1) continue;  // capped on both sides: the contour is a flat sliver
    const int other = 2 * s - *reached.begin();
    const std::vector<PointId> w = contourIds(c);
    const std::optional<std::uint32_t> d = facedContour(w, other);
    if (!d) continue;
    ++merged;
    for (std::size_t t = 0; t < tris.size(); ++t) {
      const auto [tlo, thi] = slices[t];
      if (tlo == thi && tlo == s && component[t] != largest && cloud_[tris[t][0]].contour == c)
        drop[t] = 1;
    }
    dropFacing(c, *d, std::min(s, other));
  }
  if (merged > 0 || !overlaps) return merged;
  // An island with no such cap: one of its contours overlaps a contour of the largest
  // component on an adjacent slice, but each was tiled to another partner there (a branch the
  // plan did not see: abdomen-ct, a one-voxel overlap at the end of a thin spur). The island's
  // strips in that slice pair go, with the facing strips of the other contour, and the hole
  // they leave is re-tiled as a branch.
  std::vector<char> inLargest(cloud_.contourCount(), 0);
  for (std::size_t t = 0; t < tris.size(); ++t)
    if (component[t] == largest)
      for (PointId v : tris[t]) inLargest[cloud_[v].contour] = 1;
  std::set<std::uint32_t> island;
  for (const auto& [c, reached] : facing) island.insert(c);
  island.insert(capped.begin(), capped.end());
  for (std::uint32_t c : island) {
    if (inLargest[c]) continue;
    const int s = cloud_[cloud_.contourStart[c]].slice;
    const std::vector<PointId> w = contourIds(c);
    for (const int other : {s - 1, s + 1}) {
      auto it = contoursBySlice_.find(other);
      if (it == contoursBySlice_.end()) continue;
      for (std::uint32_t d : it->second) {
        if (!inLargest[d] || !interiorsOverlap(cloud_, w, contourIds(d))) continue;
        ++merged;
        const int slab = std::min(s, other);
        for (std::size_t t = 0; t < tris.size(); ++t)
          if (slices[t].first == slab && slices[t].second == slab + 1 && component[t] != largest)
            for (PointId v : tris[t])
              if (cloud_[v].contour == c) drop[t] = 1;
        dropFacing(c, d, slab);
      }
    }
  }
  return merged;
}

bool Sewer::repairRound(int round) {
  // Found on the whole soup, exactly, as the validators will: crossing pairs and vertices whose
  // triangles form more than one fan. Either defect sits in one or two slice pairs; the fix is
  // to take out the slice-pair triangles involved, with their neighbours in the same pair (one
  // ring more each round, so a stubborn spot gets more room), and re-tile the holes this opens
  // with the seam rules, which refuse crossings. A pinched vertex loses every slice-pair
  // triangle around it, so the re-traced hole passes it once and the new fill gives it one fan.
  // Flat triangles (caps) stay: their partners are taken out instead.
  const std::vector<Triangle>& tris = result_.soup.triangles;
  // Each triangle's slices, once: the growth below asks for them per neighbour.
  std::vector<std::pair<int, int>> slices(tris.size());
  for (std::size_t t = 0; t < tris.size(); ++t) slices[t] = sliceRange(cloud_, tris[t]);
  std::vector<char> drop(tris.size(), 0);
  std::size_t defects = 0;
  std::set<int> flatSteps;
  // Triangles before freshFrom_ survived the last round, which found every crossing among them.
  // The first round searches the whole soup, the pairs the memo of the last soup sewn or
  // validated holds taken from it (a re-sew keeps nearly every triangle), and keeps this soup's
  // memo for the validation, which then tests only what the rounds and the polish change. The
  // pinched vertices and the components (for the islands below) are found beside it: three reads of
  // one soup, and the two checks are serial.
  std::vector<PointId> pinched;
  EdgeTable table;
  std::vector<std::size_t> component;
  tbb::task_group checks;
  checks.run([&] { pinched = nonManifoldVertices(tris); });
  checks.run([&] {
    table = buildEdgeTable(tris);
    component = componentLabels(tris.size(), table);
  });
  // (Should the search throw, the group's destructor waits for the checks before the vectors
  // they fill, declared before it, go.)
  CrossingMemo::Pairs found;
  if (freshFrom_ == 0) {
    found = known_ ? known_->pairs(positions_, tris) : selfIntersectingPairs(positions_, tris);
    searched_ = CrossingMemo::of(positions_, tris, found);
  } else {
    found = selfIntersectingPairs(positions_, tris, freshFrom_);
  }
  checks.wait();
  work_.stopIfCancelled();  // a run abandoned during the search stops here, not at its next fill
  for (const auto& [a, b] : found) {
    ++defects;
    const bool flatA = slices[a].first == slices[a].second;
    const bool flatB = slices[b].first == slices[b].second;
    if (flatA && flatB) {
      // Two flat fills over one polygon (a contour closed on both of its sides): both go, and
      // the contour is joined to whatever faces it, or capped once.
      flatSteps.insert(result_.soup.step[a]);
      flatSteps.insert(result_.soup.step[b]);
      continue;
    }
    if (!flatA) drop[a] = 1;
    if (!flatB) drop[b] = 1;
  }
  for (int step : flatSteps)
    for (std::size_t t = result_.steps[static_cast<std::size_t>(step)].begin;
         t < result_.steps[static_cast<std::size_t>(step)].end; ++t)
      if (slices[t].first == slices[t].second) drop[t] = 1;
  defects += pinched.size();
  // The islands' overlap merges only on an otherwise clean soup: amid other repairs an island
  // may be a passing state, and its merge would take out strips the repair needs.
  const std::size_t merges = mergeIslands(slices, component, drop, defects == 0);
  if (defects + merges == 0) {
    // A clean soup stays as it is: what was found on it holds until it changes. (Any other
    // round drops triangles at once; its topology is not kept.)
    topology_ = Topology{soupRevision_, std::move(table), std::move(component), pinched.size()};
    return true;
  }
  // The least defective soup so far, kept should later rounds do worse: crossings and pinched
  // vertices first (an island is a valid surface, a crossing is not), then islands to merge.
  if (const std::pair<std::size_t, std::size_t> rank{defects, merges}; !best_ || rank < bestRank_) {
    best_ = result_;
    best_->counts.unrepaired = defects;
    bestRank_ = rank;
  }
  ++result_.counts.repairRounds;
  {
    std::unordered_set<PointId> pin(pinched.begin(), pinched.end());
    for (std::size_t t = 0; t < tris.size(); ++t) {
      const auto [lo, hi] = slices[t];
      if (hi > lo && (pin.count(tris[t][0]) || pin.count(tris[t][1]) || pin.count(tris[t][2])))
        drop[t] = 1;
    }
  }
  // Grow through shared vertices, within the slice pair. The slice-pair triangles around each
  // vertex, as one array (aroundStart[v] .. aroundStart[v + 1]).
  std::vector<std::uint32_t> aroundStart(cloud_.size() + 1, 0), around;
  for (std::size_t t = 0; t < tris.size(); ++t)
    if (slices[t].second > slices[t].first)
      for (PointId v : tris[t]) ++aroundStart[v + 1];
  for (std::size_t v = 0; v < cloud_.size(); ++v) aroundStart[v + 1] += aroundStart[v];
  around.resize(aroundStart.back());
  {
    std::vector<std::uint32_t> fill(aroundStart.begin(), aroundStart.end() - 1);
    for (std::size_t t = 0; t < tris.size(); ++t)
      if (slices[t].second > slices[t].first)
        for (PointId v : tris[t]) around[fill[v]++] = static_cast<std::uint32_t>(t);
  }
  for (int ring = 0; ring <= round; ++ring) {
    std::vector<char> grown = drop;
    for (std::size_t t = 0; t < tris.size(); ++t) {
      if (!drop[t]) continue;
      const int lo = slices[t].first;
      for (PointId v : tris[t])
        for (std::uint32_t i = aroundStart[v]; i < aroundStart[v + 1]; ++i)
          if (slices[around[i]].first == lo) grown[around[i]] = 1;
    }
    drop = std::move(grown);
  }
  std::set<int> slabs;
  for (std::size_t t = 0; t < tris.size(); ++t)
    if (drop[t]) {
      const auto [lo, hi] = slices[t];
      for (int k = lo; k < hi; ++k) slabs.insert(k);
      if (lo == hi) {  // a flat fill closes one side or the other of its slice
        slabs.insert(lo - 1);
        slabs.insert(lo);
      }
    }
  result_.counts.repairedTriangles +=
      static_cast<std::size_t>(std::count(drop.begin(), drop.end(), 1));
  dropTriangles(drop);
  freshFrom_ = result_.soup.size();
  bridgesTried_ = 6 * static_cast<std::size_t>(round + 2);  // a stubborn saddle: wider search

  static const std::vector<std::uint32_t> kNone;
  for (int k : slabs) {
    std::vector<Triangle> slab;
    if (auto it = slabIndex_.find(k); it != slabIndex_.end())
      for (const std::size_t u : it->second | std::views::values) {
        const auto [lo, hi] = sliceRange(cloud_, result_.soup.triangles[u]);
        if (lo == k && hi == k + 1) slab.push_back(result_.soup.triangles[u]);
      }
    const std::vector<int> owners(slab.size(), -1);
    auto lo = contoursBySlice_.find(k), hi = contoursBySlice_.find(k + 1);
    const std::vector<SlabHole> holes =
        findSlabHoles(cloud_, k, lo == contoursBySlice_.end() ? kNone : lo->second,
                      hi == contoursBySlice_.end() ? kNone : hi->second, slab, owners);
    std::vector<std::vector<PointId>> open, whole;
    for (const SlabHole& hole : holes) {
      if (!hole.closed || hole.loop.size() < 2) continue;
      if (sliceRuns(cloud_, hole.loop).size() >= 2) {
        open.push_back(hole.loop);
        continue;
      }
      // A whole contour closed on this side by a cap already (its half-edges are in use) is
      // not a hole of this slice pair.
      const PointId a = hole.loop[0], b = hole.loop[1 % hole.loop.size()];
      if (!guard_.has(a, b)) whole.push_back(hole.loop);
    }
    joinWholeContours(k, open, whole);
    for (const std::vector<PointId>& loop : open) {
      Job job;
      job.slice = k;
      job.loop = loop;
      runJob(job);
    }
  }
  // A contour the repair would cap on both sides faces nothing on either: a flat sliver, left
  // out as the first pass leaves such contours out.
  std::map<std::uint32_t, int> capsPerContour;
  for (const Job& cap : caps_) ++capsPerContour[cloud_[cap.loop[0]].contour];
  for (const Job& cap : caps_)
    if (capsPerContour[cloud_[cap.loop[0]].contour] == 1) runJob(cap);
  for (const auto& [c, n] : capsPerContour)
    if (n > 1) ++result_.counts.flatContours;
  caps_.clear();
  if (options_.fallback) runFallback();
  return false;
}

void Sewer::addStep(SewKind kind, NodeId node, std::array<int, 2> patches, int slice,
                    const std::vector<Triangle>& triangles,
                    std::vector<std::vector<PointId>> polylines, double widthMm) {
  SewStep step;
  step.kind = kind;
  step.node = node;
  step.level = tree_.node(node).level;
  step.patches = patches;
  step.slice = slice;
  step.begin = result_.soup.size();
  const int id = static_cast<int>(result_.steps.size());
  if (!triangles.empty()) ++soupRevision_;
  for (const Triangle& t : triangles) {
    result_.soup.add(t, static_cast<int>(node), id);
    registerTriangle(result_.soup.size() - 1);
  }
  step.end = result_.soup.size();
  step.polylines = std::move(polylines);
  step.widthMm = widthMm;
  result_.counts.trianglesByKind[static_cast<std::size_t>(kind)] += triangles.size();
  ++result_.counts.stepsByKind[static_cast<std::size_t>(kind)];
  result_.steps.push_back(std::move(step));
}

SewingResult Sewer::run() {
  result_.patchLeaf = prep_->patchLeaf;
  result_.counts.prunedPatchTriangles = prep_->prunedTriangles;
  // The holes of each slice pair, planned in slice order.
  for (std::size_t i = 0; i < prep_->slabs.size(); ++i) planSlab(prep_->slabs[i], prep_->holes[i]);

  // A contour capped on both sides has no partner on either adjacent slice: a flat sliver with
  // no volume, left out rather than closed by two coincident caps.
  std::map<PointId, int> capsPerContour;
  for (const Job& cap : caps_) ++capsPerContour[cloud_[cap.loop[0]].contour];
  std::vector<Job> caps;
  for (Job& cap : caps_) {
    if (capsPerContour[cloud_[cap.loop[0]].contour] > 1) continue;
    caps.push_back(std::move(cap));
  }
  caps_.clear();
  for (const auto& [c, n] : capsPerContour)
    if (n > 1) ++result_.counts.flatContours;

  for (NodeId node : tree_.postOrder()) {
    for (std::size_t p = 0; p < patchTriangles_.size(); ++p) {
      if (result_.patchLeaf[p] != node) continue;
      std::vector<Triangle> accepted;
      for (const Triangle& t : patchTriangles_[p]) {
        if (guard_.tryAdd(std::span<const Triangle>(&t, 1)))
          accepted.push_back(t);
        else
          ++result_.counts.rejectedPatchTriangles;
      }
      addStep(SewKind::Patch, node, {static_cast<int>(p), -1}, -1, accepted, {}, 0.0);
    }
    auto it = jobs_.find(node);
    if (it == jobs_.end()) continue;
    std::stable_sort(it->second.begin(), it->second.end(),
                     [](const Job& a, const Job& b) { return a.widthMm < b.widthMm; });
    for (const Job& job : it->second) runJob(job);
  }
  if (options_.fillCaps)
    for (const Job& cap : caps) runJob(cap);
  if (options_.fallback) runFallback();
  bool clean = options_.repairRounds == 0;
  std::size_t stalled = 0;
  std::pair<std::size_t, std::size_t> bestSeen{std::numeric_limits<std::size_t>::max(), 0};
  for (int round = 0; round < options_.repairRounds && !clean && stalled < 2 && !work_.spent();
       ++round) {
    clean = repairRound(round);
    // Two rounds without a new best: the remaining defects are not the kind more room fixes.
    if (best_ && bestRank_ < bestSeen) {
      bestSeen = bestRank_;
      stalled = 0;
    } else {
      ++stalled;
    }
  }
  if (!clean) {
    result_.counts.unrepaired =
        selfIntersectingPairs(positions_, result_.soup.triangles, freshFrom_).size() +
        countNonManifoldVertices(result_.soup.triangles);
    if (work_.spent()) {
      // A round the work limit cut short re-tiled none of the holes it opened: the fallback
      // closed them whole (crossings unchecked), or left them open past its size. The soup kept
      // is the least open, then the least crossing, of it and the best seen at a round's start.
      auto rank = [](const SewingResult& r) {
        return std::pair{countBoundaryEdges(r.soup.triangles), r.counts.unrepaired};
      };
      if (best_ && rank(*best_) < rank(result_)) restoreBest();
    } else if (result_.counts.unrepaired == 0) {
      clean = true;
    } else if (best_ && best_->counts.unrepaired < result_.counts.unrepaired) {
      restoreBest();
    }
  }

  // On the soup kept (the last or the least defective).
  std::size_t boundaryEdges = dropOpenFlatPieces();

  // The soup kept may be an earlier round's, with loops that round's fallback could not close
  // then (their half-edges were taken by triangles since dropped). Once more on it, with the
  // guard and the slab index built afresh from it (a soup the guard refuses, with a doubled
  // half-edge, is not extended); crossings the new triangles make are counted.
  // A loop of three collinear contour points cannot be closed: a flat triangle beside it has
  // an edge through its middle point (a T-junction). That triangle goes, and the larger loop it
  // leaves is closed instead.
  if (options_.fallback && boundaryEdges > 0) {
    guard_ = HalfEdgeGuard{};
    if (guard_.tryAdd(result_.soup.triangles)) {
      rebuildSlabIndex();
      const std::size_t firstStep = result_.steps.size();
      runFallback();
      if (dropTJunctions()) {
        guard_ = HalfEdgeGuard{};
        guardInStep_ = guard_.tryAdd(result_.soup.triangles);
        rebuildSlabIndex();
        runFallback();
      }
      // The new steps' triangles: the drop above compacts the soup, so they start where the
      // first new step now begins.
      const std::size_t from =
          firstStep < result_.steps.size() ? result_.steps[firstStep].begin : result_.soup.size();
      result_.counts.unrepaired +=
          selfIntersectingPairs(positions_, result_.soup.triangles, from).size();
      boundaryEdges = countBoundaryEdges(result_.soup.triangles);
    }
  }

  // Last, on the closed soup free of crossings (the guard and the slab index are in step with it).
  if (result_.counts.unrepaired == 0 && boundaryEdges == 0 && guardInStep_ && !work_.spent())
    polishStrayFans();

  if (const Topology* known = currentTopology()) {
    const EdgeCounts edges = countEdges(known->table);
    knownDefects_.emplace(edges.boundary + edges.nonManifold + known->pinched,
                          known->component.empty() ? 0
                                                   : *std::max_element(known->component.begin(),
                                                                       known->component.end()));
  }
  if (isMirrored(cloud_.frame))
    for (Triangle& t : result_.soup.triangles) t = flipped(t);
  result_.crossingMemo = std::move(searched_);
  return std::move(result_);
}

}  // namespace

namespace {

/// One run of the sewing (a strategy, with or without the seam fallback) and what it cost.
struct SewingRun {
  SewingResult result;
  bool seamFallbackMet = false;
  std::size_t tests = 0;  ///< exact crossing tests it made
  /// Sewer::knownDefects(): the soup's open, non-manifold and pinched count, and its components
  /// less one, when the sewing counted them on the soup it returned.
  std::optional<std::pair<std::size_t, std::size_t>> knownDefects;
};

/// A strategy's first run (without the seam fallback) sewn ahead by a TBB worker, while the runs
/// before it go on here. It counts its tests on its own, within the budget left when it started;
/// it is what the same run in turn gives if it made fewer tests than the budget left by then
/// (the work limit is the only thing a run shares with the runs before it that changes, and
/// only whether it is spent matters; the SewingPreparation they share is made whole once and
/// only read). Abandoned when not needed, or once its tests and those of the runs in turn reach
/// the whole limit: it stops at its next fill, fallback or repair round.
struct RunAhead {
  int strategy = -1;
  SewingWork work;
  std::atomic<bool> abandon{false};
  std::atomic<std::size_t> inTurn{0};  ///< the tests of the runs in turn, as they publish them
  std::optional<SewingRun> run;
  std::exception_ptr error;
  /// An arena of its own: a thread waiting in another piece's parallel loop (the pieces share
  /// the default arena) never takes the run ahead up and stalls its own piece for a whole run.
  tbb::task_arena arena;
  tbb::task_group group;

  ~RunAhead() { stop(); }
  template <typename Task>
  void start(Task&& task) {
    arena.execute([&] { group.run(std::forward<Task>(task)); });
  }
  /// Until the run ahead is done; run here when no worker took it up.
  void wait() {
    arena.execute([&] { group.wait(); });
  }
  void stop() {
    if (strategy < 0) return;
    // Not group.cancel(): a cancelled task group cancels the TBB loops and task groups nested
    // in its task, which then return with their work half done, and the run would go on with
    // half results (an empty component list in its repair round) until its next fill. The flag
    // stops it there, and a run not started yet returns at once.
    abandon = true;
    wait();
    strategy = -1;
  }
};

}  // namespace

SewingResult sewFragment(const PointCloud& cloud, const TetraTree& tree,
                         const std::vector<LeafPatches>& patchesPerLeaf,
                         const SewingOptions& options, const std::atomic<bool>* cancel,
                         bool runAhead, const CrossingMemo* known, SewingPreparation* prepared) {
  validate(options);
  // The sewing is a chain of local choices (which bridge, which tiling), and a choice that is
  // right on one piece can start a cascade on another. So the strategies run in turn, from the
  // fullest to the paper's plain rules, until one gives a closed, manifold, non-crossing soup of
  // one component; if none does, the least defective is kept. A valid first strategy costs
  // nothing more.
  using Defects = std::tuple<std::size_t, std::size_t, std::size_t>;
  std::optional<SewingResult> best;
  Defects bestDefects;
  std::size_t runs = 0;
  SewingWork work;
  work.cancel = cancel;
  if (options.workPerPoint > 0)
    work.limit = std::max<std::size_t>(
        1,
        static_cast<std::size_t>(std::min(
            options.workPerPoint * static_cast<double>(std::max<std::size_t>(cloud.size(), 1000)),
            static_cast<double>(std::numeric_limits<std::size_t>::max() / 2))));
  auto sewOnce = [&](int s, bool seamFallback, SewingWork& w) {
    SewingStrategy strategy = sewingStrategy(s);
    strategy.seamFallback = seamFallback;
    const std::size_t before = w.tests;
    std::shared_ptr<const PreparedPatches> prep =
        takePrepared(prepared, cloud, tree, patchesPerLeaf, strategy.strayPatches);
    w.stopIfCancelled();  // a run abandoned while it made the preparation
    Sewer sewer(cloud, tree, options, strategy, w, std::move(prep), known);
    SewingRun r{sewer.run(), sewer.seamFallbackMet(), 0, {}};
    r.knownDefects = sewer.knownDefects();
    r.tests = w.tests - before;
    r.result.counts.strategy = s;
    r.result.counts.seamFallback = seamFallback;
    return r;
  };
  // A piece the first run does not close is a hard one (abdomen-ct label 1 runs four): from the
  // second run on, the next strategy's first run is sewn ahead, a task for a TBB worker with
  // nothing else to do. One not yet started when it is needed runs here then, and one not needed
  // never starts or stops at its next check. A worker knows nothing of the pipeline's threads,
  // though: while other pieces are sewn the run ahead shares the cores with them. The memory of
  // a second sewing is spent on the pieces that need several runs only.
  RunAhead ahead;
  work.published = &ahead.inTurn;
  auto sewAhead = [&](int s) {
    if (!runAhead || ahead.strategy >= 0 || s >= kSewingStrategyCount) return;
    ahead.strategy = s;
    ahead.abandon = false;
    ahead.run.reset();
    ahead.error = nullptr;
    ahead.inTurn = work.tests;
    ahead.work = SewingWork{};
    ahead.work.limit = work.limit - std::min(work.limit, work.tests);
    ahead.work.cancel = cancel;
    ahead.work.abandon = &ahead.abandon;
    ahead.work.inTurn = &ahead.inTurn;
    ahead.work.total = work.limit;
    ahead.start([&ahead, &sewOnce, s] {
      if (ahead.abandon) return;  // stopped before it started
      try {
        ahead.run = sewOnce(s, false, ahead.work);
      } catch (...) {
        ahead.error = std::current_exception();
      }
    });
  };
  auto runInTurn = [&](int s, bool seamFallback) {
    if (!seamFallback && ahead.strategy == s) {
      ahead.wait();
      ahead.strategy = -1;
      // The caller's cancel stops here; anything else that stopped the run ahead (the limit it
      // was sure to reach, memory for a second sewing at once) leaves the run to be sewn in
      // turn, which meets the same error if it is one.
      if (ahead.error && cancel && cancel->load()) std::rethrow_exception(ahead.error);
      if (ahead.run && ahead.run->tests < work.limit - std::min(work.limit, work.tests)) {
        work.tests += ahead.run->tests;
        return std::move(*ahead.run);
      }
      // It reached (or was sure to reach) a limit the same run in turn reaches sooner: sewn
      // again.
    }
    if (runs > 1) sewAhead(s + 1);
    return sewOnce(s, seamFallback, work);
  };
  // The first strategy always runs (a limit spent before it would leave no soup at all).
  bool seamFallbackMet = false;
  for (int run = 0; run < 2 * kSewingStrategyCount && (run == 0 || !work.spent()); ++run) {
    const int s = run / 2;
    const bool seamFallback = run % 2 == 1;
    // The seam fallback's run repeats the one before it exactly when its fallback met no loop
    // the seam fallback tries.
    if (seamFallback && !seamFallbackMet) continue;
    ++runs;
    SewingRun r = runInTurn(s, seamFallback);
    seamFallbackMet = r.seamFallbackMet;
    const std::span<const Triangle> tris = r.result.soup.triangles;
    // In order: open or non-manifold (no solid at all), crossing pairs, then extra components
    // (a piece is one connected solid, so several closed surfaces split it somewhere). The
    // pinched vertices are counted beside the edge table and the components.
    // The sewing's last repair round counted them when nothing changed the soup since.
    std::pair<std::size_t, std::size_t> topology;
    if (r.knownDefects) {
      topology = *r.knownDefects;
    } else {
      std::size_t pinched = 0;
      tbb::task_group checks;
      checks.run([&] { pinched = countNonManifoldVertices(tris); });
      const EdgeTable table = buildEdgeTable(tris);
      const EdgeCounts edges = countEdges(table);
      const std::vector<std::size_t> component = componentLabels(tris.size(), table);
      checks.wait();
      topology = {edges.boundary + edges.nonManifold + pinched,
                  component.empty() ? 0 : *std::max_element(component.begin(), component.end())};
    }
    const Defects defects{topology.first, r.result.counts.unrepaired, topology.second};
    if (!best || defects < bestDefects) {
      best = std::move(r.result);
      bestDefects = defects;
    }
    if (bestDefects == Defects{0, 0, 0}) break;
  }
  ahead.stop();
  best->counts.strategiesRun = static_cast<int>(runs);
  best->counts.workLimitReached = work.spent();
  best->counts.crossingTests = work.tests;
  return std::move(*best);
}

}  // namespace fm
