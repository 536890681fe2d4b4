#include "core/patches/Patch.h"

#include "core/mesh/TriangleSoup.h"
#include "core/patches/Branching.h"
#include "core/patches/OneToOne.h"
#include "core/patches/Pairing.h"
#include "core/patches/Polylines.h"

#include <Eigen/Geometry>  // cross
#include <Eigen/LU>        // determinant
#include <algorithm>
#include <array>
#include <cstdint>
#include <unordered_set>

namespace fm {
namespace {

/// One polyline of the cluster and what happened to it.
struct LineRecord {
  Polyline line;
  bool isolated = false;
  bool hasSliceBelow = false, hasSliceAbove = false;
  bool sewnBelow = false, sewnAbove = false;
};

/// The cluster's polylines of one slice; `eligible` are the ones sewn (not isolated).
struct SliceRecord {
  int slice = 0;
  std::vector<LineRecord> lines;
  std::vector<std::size_t> eligible;
};

bool isTiny(const Polyline& line, const PatchOptions& options) {
  return !line.closed &&
         line.points.size() <= static_cast<std::size_t>(options.isolatedRunMaxPoints);
}

std::vector<SliceRecord> classify(std::vector<SlicePolylines> slices, const PatchOptions& options) {
  std::vector<SliceRecord> records(slices.size());
  for (std::size_t s = 0; s < slices.size(); ++s) {
    const bool below = s > 0 && slices[s - 1].slice + 1 == slices[s].slice;
    const bool above = s + 1 < slices.size() && slices[s + 1].slice == slices[s].slice + 1;
    const bool hasLong = std::any_of(slices[s].polylines.begin(), slices[s].polylines.end(),
                                     [&](const Polyline& l) { return !isTiny(l, options); });
    records[s].slice = slices[s].slice;
    for (Polyline& line : slices[s].polylines) {
      LineRecord record;
      record.isolated = isTiny(line, options) && (hasLong || !(below || above));
      record.hasSliceBelow = below;
      record.hasSliceAbove = above;
      record.line = std::move(line);
      if (!record.isolated) records[s].eligible.push_back(records[s].lines.size());
      records[s].lines.push_back(std::move(record));
    }
  }
  return records;
}

void countCase(std::size_t nLower, std::size_t nUpper, PatchStats& stats) {
  ++stats.slicePairs;
  const auto [lo, hi] = std::minmax(nLower, nUpper);
  if (lo == 1 && hi == 1) {
    ++stats.oneToOne;
  } else if (lo == 1 && hi == 2) {
    ++stats.oneToTwo;
  } else if (lo == 2 && hi == 2) {
    ++stats.twoToTwo;
  } else {
    ++stats.nToM;
  }
}

/// Sews one star of a slice pair and marks its polylines as sewn toward each other.
std::vector<Triangle> sewStar(const PointCloud& cloud, const Star& star, SliceRecord& lower,
                              SliceRecord& upper, const std::vector<Polyline>& lowerLines,
                              const std::vector<Polyline>& upperLines, const PatchOptions& options,
                              PatchStats& stats) {
  const bool down = star.centreIsLower;
  SliceRecord& centreSlice = down ? lower : upper;
  SliceRecord& leafSlice = down ? upper : lower;
  const Polyline& centre = (down ? lowerLines : upperLines)[star.centre];
  LineRecord& centreRecord = centreSlice.lines[centreSlice.eligible[star.centre]];
  (down ? centreRecord.sewnAbove : centreRecord.sewnBelow) = true;
  bool closed = centre.closed;
  std::vector<const Polyline*> leaves;
  for (std::size_t l : star.leaves) {
    leaves.push_back(&(down ? upperLines : lowerLines)[l]);
    closed = closed || leaves.back()->closed;
    LineRecord& leaf = leafSlice.lines[leafSlice.eligible[l]];
    (down ? leaf.sewnBelow : leaf.sewnAbove) = true;
  }
  if (closed) ++stats.closedLoopStrips;
  if (leaves.size() > 1) {
    ++stats.oneToManyStars;
    return sewOneToMany(cloud, centre, down, leaves, options);
  }
  ++stats.oneToOneStrips;
  return down ? sewOneToOne(cloud, centre, *leaves[0], options)
              : sewOneToOne(cloud, *leaves[0], centre, options);
}

/// Pairs and sews the eligible polylines of slices `lower` and `lower + 1`.
void sewSlicePair(const PointCloud& cloud, SliceRecord& lower, SliceRecord& upper,
                  const PatchOptions& options, std::vector<Triangle>& out, PatchStats& stats) {
  if (lower.eligible.empty() || upper.eligible.empty()) return;
  countCase(lower.eligible.size(), upper.eligible.size(), stats);
  std::vector<Polyline> lowerLines, upperLines;
  for (std::size_t e : lower.eligible) lowerLines.push_back(lower.lines[e].line);
  for (std::size_t e : upper.eligible) upperLines.push_back(upper.lines[e].line);
  for (const Star& star : pairPolylines(cloud, lowerLines, upperLines, options).stars) {
    const std::vector<Triangle> strip =
        sewStar(cloud, star, lower, upper, lowerLines, upperLines, options, stats);
    out.insert(out.end(), strip.begin(), strip.end());
  }
}

/// Drops triangles that repeat a vertex, have zero area or repeat another (none are expected:
/// this is the guarantee, not the mechanism) and flips all for a mirrored grid frame.
std::vector<Triangle> finalizeTriangles(const PointCloud& cloud, std::vector<Triangle> raw,
                                        PatchStats& stats) {
  const GridFrame& f = cloud.frame;
  const bool mirrored = (f.direction * f.spacing.asDiagonal()).determinant() < 0.0;
  // The corners as dense local ids. Each corner gets room for every edge whose lower end it is
  // and every triangle whose lowest corner it is, counted over the raw triangles: flat arrays
  // filled in raw order and scanned per corner (a few entries each), where node-based sets over
  // the patch cost an allocation per entry (a third of the patch stage).
  const DenseTriangles dense = withDenseIds(raw);
  const std::vector<PointId>& ids = dense.ids;
  const std::vector<Triangle>& local = dense.triangles;
  std::vector<std::uint32_t> edgeStart(ids.size() + 1, 0), keyStart(ids.size() + 1, 0);
  for (const Triangle& t : local) {
    ++keyStart[std::min({t[0], t[1], t[2]}) + 1];
    for (int e = 0; e < 3; ++e) ++edgeStart[std::min(t[e], t[(e + 1) % 3]) + 1];
  }
  for (std::size_t v = 0; v < ids.size(); ++v) {
    edgeStart[v + 1] += edgeStart[v];
    keyStart[v + 1] += keyStart[v];
  }
  // An edge at its lower end: its upper end, and which of its two directions a kept triangle
  // runs. A patch is a manifold piece of surface: every directed edge once, so every edge in at
  // most two triangles.
  struct Edge {
    PointId upper = 0;
    bool up = false, down = false;  // lower -> upper, upper -> lower
  };
  std::vector<Edge> edges(edgeStart.back());
  std::vector<std::array<PointId, 2>> keys(keyStart.back());  // the other two corners, sorted
  std::vector<std::uint32_t> edgeEnd(edgeStart.begin(), edgeStart.end() - 1);
  std::vector<std::uint32_t> keyEnd(keyStart.begin(), keyStart.end() - 1);
  auto edgeOf = [&](PointId a, PointId b) -> Edge* {
    const PointId lo = std::min(a, b), hi = std::max(a, b);
    for (std::uint32_t i = edgeStart[lo]; i < edgeEnd[lo]; ++i)
      if (edges[i].upper == hi) return &edges[i];
    return nullptr;
  };
  std::vector<Triangle> result;
  result.reserve(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) {
    Triangle t = raw[i], l = local[i];
    Triangle key = l;  // local ids keep the order of the ids
    std::sort(key.begin(), key.end());
    const Vec3 n = (cloud[t[1]].position - cloud[t[0]].position)
                       .cross(cloud[t[2]].position - cloud[t[0]].position);
    if (key[0] == key[1] || key[1] == key[2] || n.squaredNorm() == 0.0) {
      ++stats.degenerateDropped;
      continue;
    }
    // A triangle over the corners of one before it, kept or not, is a duplicate.
    const std::array<PointId, 2> rest{key[1], key[2]};
    const auto keysBegin = keys.begin() + keyStart[key[0]], keysEnd = keys.begin() + keyEnd[key[0]];
    if (std::find(keysBegin, keysEnd, rest) != keysEnd) {
      ++stats.degenerateDropped;
      continue;
    }
    keys[keyEnd[key[0]]++] = rest;
    if (mirrored) {
      std::swap(t[1], t[2]);
      std::swap(l[1], l[2]);
    }
    // Two strips of one cone can meet over a rung (a polyline paired twice on a branching slice
    // pair); the later triangle is left out and its gap closed by the sewing.
    bool overused = false;
    for (int e = 0; e < 3 && !overused; ++e) {
      const PointId a = l[e], b = l[(e + 1) % 3];
      if (const Edge* edge = edgeOf(a, b))
        overused = (a < b ? edge->up : edge->down) || (edge->up && edge->down);
    }
    if (overused) {
      ++stats.overusedDropped;
      continue;
    }
    for (int e = 0; e < 3; ++e) {
      const PointId a = l[e], b = l[(e + 1) % 3];
      Edge* edge = edgeOf(a, b);
      if (!edge) {
        edge = &edges[edgeEnd[std::min(a, b)]++];
        edge->upper = std::max(a, b);
      }
      (a < b ? edge->up : edge->down) = true;
    }
    result.push_back(t);
  }
  return result;
}

UnsewnReason reasonFor(const LineRecord& record) {
  if (record.isolated) return UnsewnReason::IsolatedRun;
  if (!record.hasSliceBelow && !record.hasSliceAbove) return UnsewnReason::SingleSlice;
  if (!record.sewnBelow && !record.sewnAbove) return UnsewnReason::BranchEnd;
  return UnsewnReason::BeyondFinish;
}

void recordLeftovers(const std::vector<SliceRecord>& slices, Patch& patch, PatchStats& stats) {
  std::unordered_set<PointId> used;
  for (const Triangle& t : patch.triangles) used.insert(t.begin(), t.end());
  for (const SliceRecord& slice : slices) {
    for (const LineRecord& r : slice.lines) {
      if (r.isolated) {
        patch.isolatedRuns.push_back(r.line.points);
        ++stats.isolatedRuns;
        stats.isolatedPoints += r.line.points.size();
      } else {
        for (const auto& [open, toward] : {std::pair{r.hasSliceBelow && !r.sewnBelow, -1},
                                           std::pair{r.hasSliceAbove && !r.sewnAbove, +1}}) {
          if (!open) continue;
          patch.branchEnds.push_back(
              BranchEnd{slice.slice, slice.slice + toward, r.line.closed, r.line.points});
          ++stats.branchEnds;
        }
      }
      const UnsewnReason reason = reasonFor(r);
      for (PointId p : r.line.points) {
        if (used.contains(p)) continue;
        patch.unsewn.push_back(UnsewnPoint{p, reason});
        if (reason == UnsewnReason::SingleSlice) ++stats.singleSlicePoints;
        if (reason == UnsewnReason::BeyondFinish) ++stats.beyondFinishPoints;
        if (reason == UnsewnReason::BranchEnd) ++stats.branchEndPoints;
      }
    }
  }
  std::sort(patch.unsewn.begin(), patch.unsewn.end(),
            [](const UnsewnPoint& a, const UnsewnPoint& b) { return a.id < b.id; });
}

}  // namespace

Patch buildPatch(const PointCloud& cloud, std::span<const PointId> cluster,
                 const PatchOptions& options, PatchStats* stats) {
  validate(options);
  PatchStats local;
  std::vector<SliceRecord> slices = classify(extractPolylines(cloud, cluster), options);

  std::vector<Triangle> raw;
  for (std::size_t s = 0; s + 1 < slices.size(); ++s) {
    if (slices[s + 1].slice != slices[s].slice + 1) continue;
    sewSlicePair(cloud, slices[s], slices[s + 1], options, raw, local);
  }
  Patch patch;
  patch.triangles = finalizeTriangles(cloud, std::move(raw), local);
  recordLeftovers(slices, patch, local);

  std::vector<PointId> points;
  for (const SliceRecord& slice : slices) {
    for (const LineRecord& r : slice.lines) {
      points.insert(points.end(), r.line.points.begin(), r.line.points.end());
    }
  }
  const TriangleSetReport report = checkTriangles(cloud, patch.triangles, points);
  local.points = points.size();
  local.triangles = report.triangles;
  local.uncoveredPoints = report.uncoveredPoints;
  local.nonManifoldEdges = report.nonManifoldEdges;
  local.misorientedEdges = report.misorientedEdges;
  local.boundaryEdges = report.boundaryEdges;
  local.nonManifoldVertices = report.nonManifoldVertices;
  local.minAngles = report.minAngles;
  if (stats) *stats = local;
  return patch;
}

const char* toString(UnsewnReason reason) {
  switch (reason) {
    case UnsewnReason::SingleSlice:
      return "single slice";
    case UnsewnReason::BranchEnd:
      return "branch end";
    case UnsewnReason::IsolatedRun:
      return "isolated run";
    case UnsewnReason::BeyondFinish:
      return "beyond finish distance";
  }
  return "unknown";
}

}  // namespace fm
