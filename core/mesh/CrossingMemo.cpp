#include "core/mesh/CrossingMemo.h"

#include "core/mesh/SelfIntersection.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>
#include <algorithm>
#include <atomic>
#include <optional>

namespace fm {
namespace {

constexpr int kKeyBits = 21;
constexpr std::uint64_t kKeyLimit = std::uint64_t{1} << kKeyBits;

// A triangle's corner set as one integer (the three indices sorted, 21 bits each); none when an
// index does not fit.
std::optional<std::uint64_t> keyOf(const Triangle& t) {
  std::uint64_t a = t[0], b = t[1], c = t[2];
  if (a >= kKeyLimit || b >= kKeyLimit || c >= kKeyLimit) return std::nullopt;
  if (a > b) std::swap(a, b);
  if (b > c) std::swap(b, c);
  if (a > b) std::swap(a, b);
  return a | b << kKeyBits | c << 2 * kKeyBits;
}

// Every triangle's key, in parallel; empty when one does not fit.
std::vector<std::uint64_t> keysOf(std::span<const Triangle> triangles) {
  std::vector<std::uint64_t> keys(triangles.size());
  std::atomic<bool> fits{true};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, triangles.size()), [&](const auto& range) {
    for (std::size_t i = range.begin(); i < range.end(); ++i) {
      const std::optional<std::uint64_t> key = keyOf(triangles[i]);
      if (!key) {
        fits = false;
        return;
      }
      keys[i] = *key;
    }
  });
  if (!fits) keys.clear();
  return keys;
}

}  // namespace

CrossingMemo::Pairs CrossingMemo::pairs(std::span<const Vec3> positions,
                                        std::span<const Triangle> triangles,
                                        std::size_t* held) const {
  if (held) *held = 0;
  // Equal values, not bits: -0 and +0 are one coordinate to the exact predicates. A memo holds
  // finite positions only (of()), so equal positions are finite too.
  if (!held_ ||
      !std::equal(positions.begin(), positions.end(), positions_.begin(), positions_.end()))
    return selfIntersectingPairs(positions, triangles);
  const std::vector<std::uint64_t> keys = keysOf(triangles);
  if (keys.size() != triangles.size()) return selfIntersectingPairs(positions, triangles);

  // Every triangle's key with its index, sorted: which the memo holds is one merge with its
  // sorted keys (a binary search per triangle, each a chain of cache misses, took longer than
  // the sort), and the held ones, in key order, are where its pairs are looked up below.
  std::vector<std::pair<std::uint64_t, std::uint32_t>> byKey(triangles.size());
  tbb::parallel_for(std::size_t{0}, triangles.size(), [&](std::size_t i) {
    byKey[i] = {keys[i], static_cast<std::uint32_t>(i)};
  });
  tbb::parallel_sort(byKey.begin(), byKey.end());
  std::vector<char> isHeld(triangles.size(), 0);
  {
    auto m = keys_.begin();
    std::size_t kept = 0;
    for (const auto& entry : byKey) {
      while (m != keys_.end() && *m < entry.first) ++m;
      if (m == keys_.end()) break;
      if (*m != entry.first) continue;
      isHeld[entry.second] = 1;
      byKey[kept++] = entry;
    }
    byKey.resize(kept);
  }

  // The triangles the memo holds first (in soup order), then the others: the search is asked
  // only for the pairs with one of the others.
  std::vector<std::uint32_t> order;  // position in the reordered soup -> index in triangles
  order.reserve(triangles.size());
  for (std::size_t i = 0; i < triangles.size(); ++i)
    if (isHeld[i]) order.push_back(static_cast<std::uint32_t>(i));
  const std::size_t firstNew = order.size();
  if (held) *held = firstNew;
  for (std::size_t i = 0; i < triangles.size(); ++i)
    if (!isHeld[i]) order.push_back(static_cast<std::uint32_t>(i));

  Pairs result;
  if (firstNew < triangles.size()) {
    std::vector<Triangle> reordered(triangles.size());
    for (std::size_t k = 0; k < order.size(); ++k) reordered[k] = triangles[order[k]];
    for (const auto& [a, b] : selfIntersectingPairs(positions, reordered, firstNew))
      result.emplace_back(std::min(order[a], order[b]), std::max(order[a], order[b]));
  }

  // The memo's pairs, for every triangle with each corner set (a soup may repeat one).
  auto withKey = [&byKey](std::uint64_t key) {
    return std::equal_range(byKey.begin(), byKey.end(), std::pair{key, std::uint32_t{0}},
                            [](const auto& x, const auto& y) { return x.first < y.first; });
  };
  for (const auto& [ka, kb] : crossing_) {
    const auto [aBegin, aEnd] = withKey(ka);
    if (aBegin == aEnd) continue;
    const auto [bBegin, bEnd] = withKey(kb);
    for (auto a = aBegin; a != aEnd; ++a)
      for (auto b = bBegin; b != bEnd; ++b)
        result.emplace_back(std::min(a->second, b->second), std::max(a->second, b->second));
  }
  std::sort(result.begin(), result.end());
  return result;
}

CrossingMemo CrossingMemo::of(std::span<const Vec3> positions, std::span<const Triangle> triangles,
                              const Pairs& found) {
  CrossingMemo memo;
  // An infinite corner makes the predicates' answer depend on the order of a pair's corners
  // (the review found such pairs), so no pair over one is taken as known.
  if (!std::all_of(positions.begin(), positions.end(), [](const Vec3& p) { return p.allFinite(); }))
    return memo;
  std::vector<std::uint64_t> keys = keysOf(triangles);
  if (keys.size() != triangles.size()) return memo;
  memo.crossing_.reserve(found.size());
  for (const auto& [i, j] : found)
    memo.crossing_.emplace_back(std::min(keys[i], keys[j]), std::max(keys[i], keys[j]));
  std::sort(memo.crossing_.begin(), memo.crossing_.end());
  memo.crossing_.erase(std::unique(memo.crossing_.begin(), memo.crossing_.end()),
                       memo.crossing_.end());
  tbb::parallel_sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  memo.keys_ = std::move(keys);
  memo.positions_.assign(positions.begin(), positions.end());
  memo.held_ = true;
  return memo;
}

CrossingMemo::Pairs CrossingMemo::update(std::span<const Vec3> positions,
                                         std::span<const Triangle> triangles) {
  std::size_t held = 0;
  Pairs found = pairs(positions, triangles, &held);
  *this = of(positions, triangles, found);
  lastHeld_ = held;
  return found;
}

}  // namespace fm
