#include "core/patches/OneToOne.h"

#include "core/patches/PolylineDistance.h"
#include "core/patches/Strip.h"

#include <cassert>
#include <limits>
#include <utility>

namespace fm {
namespace {

/// The pair (s, t) minimising |a_s b_t|: where two loops are cut.
std::pair<std::size_t, std::size_t> closestPair(const PointCloud& cloud, std::span<const PointId> a,
                                                std::span<const PointId> b) {
  std::pair<std::size_t, std::size_t> best{0, 0};
  double bestSq = std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < a.size(); ++s) {
    for (std::size_t t = 0; t < b.size(); ++t) {
      const double sq = (cloud[a[s]].position - cloud[b[t]].position).squaredNorm();
      if (sq < bestSq) {
        bestSq = sq;
        best = {s, t};
      }
    }
  }
  return best;
}

/// Nearest point to @p query among the first half (rounded up) of @p line. Only the first half
/// is searched so that a U-shaped polyline cannot send the start to its other arm.
std::size_t nearestInFirstHalf(const PointCloud& cloud, PointId query,
                               std::span<const PointId> line) {
  return nearestIndex(cloud, query, line.first((line.size() + 1) / 2));
}

StripPlan openToOpenPlan(const PointCloud& cloud, std::span<const PointId> a,
                         std::span<const PointId> b) {
  StripPlan plan;
  const std::size_t s = nearestInFirstHalf(cloud, b.front(), a);
  const std::size_t t = nearestInFirstHalf(cloud, a.front(), b);
  if (distanceMm(cloud, a.front(), b[t]) <= distanceMm(cloud, a[s], b.front())) {
    plan.upperStart = t;
  } else {
    plan.lowerStart = s;
  }
  return plan;
}

}  // namespace

std::vector<Triangle> sewOneToOne(const PointCloud& cloud, const Polyline& lower,
                                  const Polyline& upper, const PatchOptions& options) {
  assert(!lower.points.empty() && !upper.points.empty());
  const double limit = options.finishFactor * meanDistanceMm(cloud, lower.points, upper.points);
  std::vector<PointId> a, b;
  StripPlan plan;
  if (lower.closed && upper.closed) {
    const auto [s, t] = closestPair(cloud, lower.points, upper.points);
    a = sewingSequence(lower, s);
    b = sewingSequence(upper, t);
    plan.fanAll = true;
  } else if (lower.closed) {
    b = sewingSequence(upper);
    a = sewingSequence(lower, nearestIndex(cloud, b.front(), lower.points));
  } else if (upper.closed) {
    a = sewingSequence(lower);
    b = sewingSequence(upper, nearestIndex(cloud, a.front(), upper.points));
  } else {
    a = sewingSequence(lower);
    b = sewingSequence(upper);
    plan = openToOpenPlan(cloud, a, b);
  }
  plan.finishLimitMm = limit;
  return sewStrip(cloud, a, b, plan).triangles;
}

}  // namespace fm
