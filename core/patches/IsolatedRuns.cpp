#include "core/patches/IsolatedRuns.h"

#include "core/geometry/Error.h"

#include <algorithm>
#include <cstdint>
#include <string>

namespace fm {
namespace {

constexpr std::int64_t kNoCluster = -1;

std::vector<std::int64_t> ownerOfEachPoint(const PointCloud& cloud,
                                           const std::vector<std::vector<PointId>>& clusters) {
  std::vector<std::int64_t> owner(cloud.size(), kNoCluster);
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    for (PointId id : clusters[c]) {
      if (id >= cloud.size()) {
        throw InputError("Cluster " + std::to_string(c) + " holds point id " + std::to_string(id) +
                         " beyond the point cloud's " + std::to_string(cloud.size()) + " points.");
      }
      if (owner[id] != kNoCluster && owner[id] != static_cast<std::int64_t>(c)) {
        throw InputError("Point " + std::to_string(id) + " is in clusters " +
                         std::to_string(owner[id]) + " and " + std::to_string(c) +
                         "; clusters must not overlap.");
      }
      owner[id] = static_cast<std::int64_t>(c);
    }
  }
  return owner;
}

struct Run {
  std::size_t first = 0;  ///< offset in the contour
  std::size_t length = 0;
  std::int64_t owner = kNoCluster;
};

/// Maximal runs of equal owner around one contour, starting at an owner change; empty when the
/// whole contour has one owner.
std::vector<Run> runsOfContour(const std::vector<std::int64_t>& owner, PointId begin,
                               std::size_t n) {
  std::size_t start = n;
  for (std::size_t k = 0; k < n; ++k) {
    if (owner[begin + k] != owner[begin + (k + n - 1) % n]) {
      start = k;
      break;
    }
  }
  std::vector<Run> runs;
  if (start == n) return runs;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t offset = (start + k) % n;
    const std::int64_t o = owner[begin + offset];
    if (runs.empty() || runs.back().owner != o) runs.push_back(Run{offset, 0, o});
    ++runs.back().length;
  }
  return runs;
}

std::int64_t newOwner(const Run& run, const Run& before, const Run& after,
                      std::size_t maxRunPoints) {
  if (run.owner == kNoCluster || run.length > maxRunPoints) return run.owner;
  if (before.owner == after.owner) return before.owner == kNoCluster ? run.owner : before.owner;
  const Run* best = nullptr;
  for (const Run* r : {&before, &after}) {
    if (r->owner != kNoCluster && r->length > run.length && (!best || r->length > best->length)) {
      best = r;
    }
  }
  return best ? best->owner : run.owner;
}

}  // namespace

AbsorbResult absorbIsolatedRuns(const PointCloud& cloud,
                                std::vector<std::vector<PointId>>& clusters, int maxRunPoints) {
  AbsorbResult result;
  if (maxRunPoints <= 0) return result;
  const std::vector<std::int64_t> owner = ownerOfEachPoint(cloud, clusters);
  std::vector<std::int64_t> updated = owner;
  for (std::size_t c = 0; c < cloud.contourCount(); ++c) {
    const PointId begin = cloud.contourStart[c];
    const std::size_t n = cloud.contourStart[c + 1] - begin;
    const std::vector<Run> runs = runsOfContour(owner, begin, n);
    for (std::size_t r = 0; r < runs.size(); ++r) {
      const Run& before = runs[(r + runs.size() - 1) % runs.size()];
      const Run& after = runs[(r + 1) % runs.size()];
      const std::int64_t target =
          newOwner(runs[r], before, after, static_cast<std::size_t>(maxRunPoints));
      if (target == runs[r].owner) continue;
      ++result.runs;
      result.points += runs[r].length;
      for (std::size_t k = 0; k < runs[r].length; ++k) {
        updated[begin + (runs[r].first + k) % n] = target;
      }
    }
  }
  if (result.runs == 0) return result;
  for (auto& cluster : clusters) cluster.clear();
  for (PointId id = 0; id < cloud.size(); ++id) {
    if (updated[id] != kNoCluster) clusters[static_cast<std::size_t>(updated[id])].push_back(id);
  }
  return result;
}

}  // namespace fm
