#include "core/mesh/SelfIntersection.h"

#include "core/mesh/Predicates.h"
#include "core/mesh/TriangleIntersection.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace fm {
namespace {

struct Box {
  Vec3 lo, hi;
  bool overlaps(const Box& o) const {
    return (lo.array() <= o.hi.array()).all() && (o.lo.array() <= hi.array()).all();
  }
};

// Cells are indexed from the bounding box's corner; 21 bits per axis fit one 64-bit key.
class Grid {
 public:
  static constexpr std::int64_t kMaxCells = (1 << 21) - 1;

  Grid(const Box& bounds, double cellSize) : origin_(bounds.lo), size_(cellSize) {
    const double extent = (bounds.hi - bounds.lo).maxCoeff();
    if (!(size_ > 0) || extent / size_ > static_cast<double>(kMaxCells)) {
      size_ = std::max(extent / static_cast<double>(kMaxCells), 1e-300);
    }
  }

  std::array<std::int64_t, 3> cell(const Vec3& p) const {
    std::array<std::int64_t, 3> c{};
    for (int k = 0; k < 3; ++k) {
      const double f = std::floor((p[k] - origin_[k]) / size_);
      c[k] = std::clamp<std::int64_t>(static_cast<std::int64_t>(f), 0, kMaxCells);
    }
    return c;
  }

  static std::uint64_t key(const std::array<std::int64_t, 3>& c) {
    return static_cast<std::uint64_t>(c[0]) | (static_cast<std::uint64_t>(c[1]) << 21) |
           (static_cast<std::uint64_t>(c[2]) << 42);
  }

 private:
  Vec3 origin_;
  double size_;
};

bool sameCorners(Triangle a, Triangle b) {
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  return a == b;
}

}  // namespace

bool isDegenerate(std::span<const Vec3> positions, const Triangle& t) {
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return true;
  return collinear(positions[t[0]], positions[t[1]], positions[t[2]]);
}

std::vector<std::pair<std::size_t, std::size_t>> selfIntersectingPairs(
    std::span<const Vec3> positions, std::span<const Triangle> triangles) {
  std::vector<std::size_t> live;
  std::vector<Box> boxes(triangles.size());
  Box bounds{Vec3::Constant(HUGE_VAL), Vec3::Constant(-HUGE_VAL)};
  double sizeSum = 0;
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    if (isDegenerate(positions, triangles[i])) continue;
    const Vec3 &a = positions[triangles[i][0]], &b = positions[triangles[i][1]],
               &c = positions[triangles[i][2]];
    boxes[i] = {a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c)};
    bounds = {bounds.lo.cwiseMin(boxes[i].lo), bounds.hi.cwiseMax(boxes[i].hi)};
    sizeSum += (boxes[i].hi - boxes[i].lo).maxCoeff();
    live.push_back(i);
  }
  std::vector<std::pair<std::size_t, std::size_t>> result;
  if (live.size() < 2) return result;

  const Grid grid(bounds, sizeSum / static_cast<double>(live.size()));
  std::vector<std::pair<std::uint64_t, std::size_t>> entries;  // (cell key, triangle)
  for (std::size_t i : live) {
    const auto lo = grid.cell(boxes[i].lo), hi = grid.cell(boxes[i].hi);
    for (std::int64_t z = lo[2]; z <= hi[2]; ++z)
      for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
        for (std::int64_t x = lo[0]; x <= hi[0]; ++x) entries.emplace_back(Grid::key({x, y, z}), i);
  }
  std::sort(entries.begin(), entries.end());

  for (std::size_t begin = 0; begin < entries.size();) {
    std::size_t end = begin;
    while (end < entries.size() && entries[end].first == entries[begin].first) ++end;
    for (std::size_t p = begin; p < end; ++p) {
      for (std::size_t q = p + 1; q < end; ++q) {
        const std::size_t i = entries[p].second, j = entries[q].second;
        if (!boxes[i].overlaps(boxes[j])) continue;
        // A pair whose boxes share several cells is tested only in the cell holding the lowest
        // corner of the boxes' overlap.
        const Vec3 overlapLo = boxes[i].lo.cwiseMax(boxes[j].lo);
        if (Grid::key(grid.cell(overlapLo)) != entries[begin].first) continue;
        if (sameCorners(triangles[i], triangles[j])) continue;
        if (trianglesIntersect(positions, triangles[i], triangles[j])) result.emplace_back(i, j);
      }
    }
    begin = end;
  }
  std::sort(result.begin(), result.end());
  return result;
}

}  // namespace fm
