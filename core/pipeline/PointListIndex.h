#pragma once
/// @file PointListIndex.h
/// The point lists a stage's last run made its results from, found again by value. A leaf's
/// clusters depend on the leaf's points (in order) and the cluster distance only, a cluster's
/// patch on the cluster's points and the patch options only: a re-run takes the result of every
/// list it meets again instead of making it anew (FragmentMesher).
#include "core/geometry/PointCloud.h"

#include <boost/container_hash/hash.hpp>

#include <algorithm>
#include <cstddef>
#include <optional>
#include <span>
#include <unordered_map>
#include <utility>
#include <vector>

namespace fm {

class PointListIndex {
 public:
  PointListIndex() = default;
  /// Indexes @p lists: their results are to be kept in the same order by the caller.
  explicit PointListIndex(std::vector<std::vector<PointId>> lists) : lists_(std::move(lists)) {
    for (std::size_t i = 0; i < lists_.size(); ++i) byHash_.emplace(hashOf(lists_[i]), i);
  }

  /// The index of a list equal to @p points, each list found once (a second equal list is not
  /// given the same result); none when no list is.
  std::optional<std::size_t> take(std::span<const PointId> points) {
    const auto [first, end] = byHash_.equal_range(hashOf(points));
    for (auto it = first; it != end; ++it)
      if (std::ranges::equal(lists_[it->second], points)) {
        const std::size_t index = it->second;
        byHash_.erase(it);
        return index;
      }
    return std::nullopt;
  }

  std::size_t size() const { return lists_.size(); }

 private:
  static std::size_t hashOf(std::span<const PointId> points) {
    return boost::hash_range(points.begin(), points.end());
  }

  std::vector<std::vector<PointId>> lists_;
  std::unordered_multimap<std::size_t, std::size_t> byHash_;
};

}  // namespace fm
