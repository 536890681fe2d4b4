#include "core/patches/Branching.h"

#include "core/patches/PolylineDistance.h"
#include "core/patches/Strip.h"

#include <algorithm>
#include <cassert>
#include <numeric>

namespace fm {
namespace {

struct Leaf {
  std::vector<PointId> sequence;
  std::size_t position = 0;  ///< index on the centre sequence nearest sequence.front()
};

std::size_t farthestFrom(const PointCloud& cloud, const Polyline& line,
                         std::span<const PointId> other) {
  std::size_t best = 0;
  double bestDist = -1.0;
  for (std::size_t s = 0; s < line.points.size(); ++s) {
    const PointId p = line.points[s];
    const double d = distanceMm(cloud, p, other[nearestIndex(cloud, p, other)]);
    if (d > bestDist) {
      bestDist = d;
      best = s;
    }
  }
  return best;
}

std::vector<Leaf> orderedLeaves(const PointCloud& cloud, std::span<const PointId> centre,
                                std::span<const Polyline* const> leaves) {
  std::vector<Leaf> result;
  for (const Polyline* line : leaves) {
    Leaf leaf;
    leaf.sequence = sewingSequence(*line, line->closed ? farthestFrom(cloud, *line, centre) : 0);
    leaf.position = nearestIndex(cloud, leaf.sequence.front(), centre);
    result.push_back(std::move(leaf));
  }
  std::stable_sort(result.begin(), result.end(),
                   [](const Leaf& x, const Leaf& y) { return x.position < y.position; });
  return result;
}

}  // namespace

std::vector<Triangle> sewOneToMany(const PointCloud& cloud, const Polyline& centre,
                                   bool centreIsLower, std::span<const Polyline* const> leaves,
                                   const PatchOptions& options) {
  assert(!leaves.empty());
  std::vector<PointId> c = sewingSequence(centre);
  std::vector<Leaf> ordered = orderedLeaves(cloud, c, leaves);
  if (centre.closed) {
    c = sewingSequence(centre, ordered.front().position);
    ordered = orderedLeaves(cloud, c, leaves);
  }

  std::vector<Triangle> triangles;
  std::size_t cur = 0;  // C points before cur belong to earlier leaves
  for (std::size_t r = 0; r < ordered.size(); ++r) {
    // Once C is used up the remaining leaves share its last point: a pinch beats leaving them.
    const std::span<const PointId> rest =
        std::span<const PointId>(c).subspan(std::min(cur, c.size() - 1));
    const std::span<const PointId> leaf = ordered[r].sequence;
    StripPlan plan;
    plan.finishLimitMm = options.finishFactor * directedMeanDistanceMm(cloud, leaf, c);
    plan.centreIsLower = centreIsLower;
    if (r + 1 < ordered.size()) plan.nextBranchStart = ordered[r + 1].sequence.front();
    const std::size_t start = nearestIndex(cloud, leaf.front(), rest);
    (centreIsLower ? plan.lowerStart : plan.upperStart) = start;
    const StripResult strip =
        centreIsLower ? sewStrip(cloud, rest, leaf, plan) : sewStrip(cloud, leaf, rest, plan);
    if (strip.triangles.empty()) continue;
    triangles.insert(triangles.end(), strip.triangles.begin(), strip.triangles.end());
    // The next leaf starts past the last C point this one used: sharing that point would pinch
    // the patch boundary there (two fans meeting at one vertex) instead of leaving one notch.
    cur = std::min(cur, c.size() - 1) + (centreIsLower ? strip.lowerEnd : strip.upperEnd);
  }
  return triangles;
}

}  // namespace fm
