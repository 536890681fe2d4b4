#include "core/patches/PolylineDistance.h"

#include <cassert>
#include <limits>

namespace fm {

double distanceMm(const PointCloud& cloud, PointId a, PointId b) {
  return (cloud[a].position - cloud[b].position).norm();
}

double directedMeanDistanceMm(const PointCloud& cloud, std::span<const PointId> from,
                              std::span<const PointId> to) {
  assert(!from.empty() && !to.empty());
  double sum = 0.0;
  for (PointId p : from) sum += distanceMm(cloud, p, to[nearestIndex(cloud, p, to)]);
  return sum / static_cast<double>(from.size());
}

double meanDistanceMm(const PointCloud& cloud, std::span<const PointId> a,
                      std::span<const PointId> b) {
  return 0.5 * (directedMeanDistanceMm(cloud, a, b) + directedMeanDistanceMm(cloud, b, a));
}

std::size_t nearestIndex(const PointCloud& cloud, PointId query,
                         std::span<const PointId> candidates, std::size_t begin) {
  assert(begin < candidates.size());
  std::size_t best = begin;
  double bestSq = std::numeric_limits<double>::infinity();
  for (std::size_t i = begin; i < candidates.size(); ++i) {
    const double sq = (cloud[query].position - cloud[candidates[i]].position).squaredNorm();
    if (sq < bestSq) {
      bestSq = sq;
      best = i;
    }
  }
  return best;
}

}  // namespace fm
