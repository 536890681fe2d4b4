#include "core/mesh/SelfIntersection.h"

#include "core/mesh/Predicates.h"
#include "core/mesh/TriangleIntersection.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/parallel_sort.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace fm {
namespace {

struct Box {
  Vec3 lo, hi;
  // Along z first: on a CT surface most boxes that meet in x and y lie in other slabs.
  bool overlaps(const Box& o) const {
    return lo.z() <= o.hi.z() && o.lo.z() <= hi.z() && lo.x() <= o.hi.x() && o.lo.x() <= hi.x() &&
           lo.y() <= o.hi.y() && o.lo.y() <= hi.y();
  }
};

// Spreads the low 21 bits of @p x to every third bit (bit k to bit 3k).
std::uint64_t spreadBits(std::uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}

// A bounding-box hierarchy over the triangles, traversed against itself: every pair of
// triangles whose boxes overlap is met exactly once, whatever the spread of triangle sizes (a
// cap fan of long thin triangles next to fine slice strips made a uniform grid quadratic).
// The items are put in Morton order of their box centres once (a sort of integer keys) and
// the tree halves that order, its boxes united bottom-up: a linear pass per build instead of
// a median selection per level, which cost more than the traversal on a 500 k-triangle soup.
// The leaves' boxes are copied in item order, so a leaf pair reads two runs of memory.
class BoxTree {
 public:
  /// Only pairs with at least one item >= @p firstNew are visited (0: every pair).
  BoxTree(const std::vector<Box>& boxes, std::vector<std::uint32_t> items,
          std::uint32_t firstNew = 0)
      : firstNew_(firstNew) {
    // No node at all for no items: an empty leaf would read as an inner node (count 0) and the
    // traversal would recurse into node 0 for ever (a soup of degenerate triangles only).
    if (items.empty()) return;
    Box all{Vec3::Constant(HUGE_VAL), Vec3::Constant(-HUGE_VAL)};
    for (std::uint32_t i : items)
      all = {all.lo.cwiseMin(boxes[i].lo), all.hi.cwiseMax(boxes[i].hi)};
    const Vec3 extent = (all.hi - all.lo).cwiseMax(Vec3::Constant(1e-300));
    const Vec3 scale = Vec3::Constant(double((1 << 21) - 1)).cwiseQuotient(2 * extent);
    // In range before the cast: coordinates near the double's limit overflow the extent to
    // infinity and the scale to 0 (NaN here); the order is then arbitrary, never undefined.
    auto cell = [](double v) -> std::uint64_t {
      constexpr double kCells = 1 << 21;
      return v >= 0 && v < kCells ? static_cast<std::uint64_t>(v) : v >= kCells ? (1 << 21) - 1 : 0;
    };
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(items.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, items.size()), [&](const auto& range) {
      for (std::size_t k = range.begin(); k < range.end(); ++k) {
        const Box& b = boxes[items[k]];
        const Vec3 q = (b.lo + b.hi - 2 * all.lo).cwiseProduct(scale);
        keyed[k] = {
            spreadBits(cell(q.x())) | spreadBits(cell(q.y())) << 1 | spreadBits(cell(q.z())) << 2,
            items[k]};
      }
    });
    tbb::parallel_sort(keyed.begin(), keyed.end());  // keys with their items: a total order
    items_.resize(keyed.size());
    itemBoxes_.resize(keyed.size());
    for (std::size_t k = 0; k < keyed.size(); ++k) {
      items_[k] = keyed[k].second;
      itemBoxes_[k] = boxes[keyed[k].second];
    }
    nodes_.reserve(items_.size() / 2 + 2);
    build(0, static_cast<std::uint32_t>(items_.size()));
  }

  /// Calls @p visit(i, j) for every pair of items whose boxes overlap, each pair once, from
  /// several threads at once on a large tree: the top levels' subtrees and the pairs across
  /// their splits are tasks of their own.
  template <typename Visit>
  void overlappingPairs(const Visit& visit) const {
    if (nodes_.empty()) return;
    constexpr std::size_t kParallelItems = 4096;
    selfPairs(0, items_.size() < kParallelItems ? 0 : kTaskLevels, visit);
  }

  /// Calls @p visit(item, i) for every item i whose box overlaps @p box (an item outside the
  /// tree). A stack walk: queries from many threads or loops need no recursion.
  template <typename Visit>
  void overlapping(const Box& box, std::uint32_t item, const Visit& visit) const {
    if (nodes_.empty()) return;
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& n = nodes_[stack[--top]];
      if (!n.box.overlaps(box)) continue;
      if (n.count > 0) {
        for (std::uint32_t k = n.first; k < n.first + n.count; ++k)
          if (itemBoxes_[k].overlaps(box))
            visit(std::min(item, items_[k]), std::max(item, items_[k]));
        continue;
      }
      stack[top++] = n.left;
      stack[top++] = n.right;
    }
  }

 private:
  static constexpr std::uint32_t kLeafSize = 8;
  static constexpr int kTaskLevels = 4;  // 3^4 tasks and more: enough to balance a few cores

  template <typename Visit>
  void selfPairs(std::uint32_t a, int levels, const Visit& visit) const {
    const Node& n = nodes_[a];
    if (levels == 0 || n.count > 0 || !n.fresh) {
      descend(a, a, visit);
      return;
    }
    tbb::parallel_invoke([&] { selfPairs(n.left, levels - 1, visit); },
                         [&] { selfPairs(n.right, levels - 1, visit); },
                         [&] { crossPairs(n.left, n.right, levels - 1, visit); });
  }

  template <typename Visit>
  void crossPairs(std::uint32_t a, std::uint32_t b, int levels, const Visit& visit) const {
    const Node &na = nodes_[a], &nb = nodes_[b];
    if (levels == 0 || (na.count > 0 && nb.count > 0) || !na.box.overlaps(nb.box)) {
      descend(a, b, visit);
      return;
    }
    const bool splitA =
        nb.count > 0 || (na.count == 0 && (na.box.hi - na.box.lo).squaredNorm() >=
                                              (nb.box.hi - nb.box.lo).squaredNorm());
    const Node& split = splitA ? na : nb;
    const std::uint32_t other = splitA ? b : a;
    tbb::parallel_invoke([&] { crossPairs(split.left, other, levels - 1, visit); },
                         [&] { crossPairs(split.right, other, levels - 1, visit); });
  }

  struct Node {
    Box box{Vec3::Zero(), Vec3::Zero()};
    std::uint32_t first = 0, count = 0;  // leaf: items_[first, first + count)
    std::uint32_t left = 0, right = 0;   // inner node (count == 0)
    bool fresh = true;                   // holds an item >= firstNew_
  };

  std::uint32_t build(std::uint32_t first, std::uint32_t count) {
    const auto index = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back({});
    if (count <= kLeafSize) {
      Box box{Vec3::Constant(HUGE_VAL), Vec3::Constant(-HUGE_VAL)};
      bool fresh = false;
      for (std::uint32_t k = first; k < first + count; ++k) {
        box = {box.lo.cwiseMin(itemBoxes_[k].lo), box.hi.cwiseMax(itemBoxes_[k].hi)};
        fresh = fresh || items_[k] >= firstNew_;
      }
      nodes_[index] = {box, first, count, 0, 0, fresh};
      return index;
    }
    const std::uint32_t left = build(first, count / 2);
    const std::uint32_t right = build(first + count / 2, count - count / 2);
    const Node &l = nodes_[left], &r = nodes_[right];
    nodes_[index] = {{l.box.lo.cwiseMin(r.box.lo), l.box.hi.cwiseMax(r.box.hi)},
                     0,
                     0,
                     left,
                     right,
                     l.fresh || r.fresh};
    return index;
  }

  template <typename Visit>
  void descend(std::uint32_t a, std::uint32_t b, const Visit& visit) const {
    const Node &na = nodes_[a], &nb = nodes_[b];
    if (!na.fresh && !nb.fresh) return;
    if (a == b) {
      if (na.count > 0) {
        for (std::uint32_t i = na.first; i < na.first + na.count; ++i) {
          for (std::uint32_t j = i + 1; j < na.first + na.count; ++j) test(i, j, visit);
        }
        return;
      }
      descend(na.left, na.left, visit);
      descend(na.right, na.right, visit);
      descend(na.left, na.right, visit);
      return;
    }
    if (!na.box.overlaps(nb.box)) return;
    if (na.count > 0 && nb.count > 0) {
      // Only the items of a that meet b's box can meet one of b's items.
      for (std::uint32_t i = na.first; i < na.first + na.count; ++i) {
        if (!itemBoxes_[i].overlaps(nb.box)) continue;
        for (std::uint32_t j = nb.first; j < nb.first + nb.count; ++j) test(i, j, visit);
      }
      return;
    }
    // Split the node that is an inner node, the larger one when both are.
    const bool splitA =
        nb.count > 0 || (na.count == 0 && (na.box.hi - na.box.lo).squaredNorm() >=
                                              (nb.box.hi - nb.box.lo).squaredNorm());
    if (splitA) {
      descend(na.left, b, visit);
      descend(na.right, b, visit);
    } else {
      descend(a, nb.left, visit);
      descend(a, nb.right, visit);
    }
  }

  template <typename Visit>
  void test(std::uint32_t k, std::uint32_t m, const Visit& visit) const {  // positions in items_
    if (!itemBoxes_[k].overlaps(itemBoxes_[m])) return;
    const std::uint32_t i = items_[k], j = items_[m];
    if (std::max(i, j) >= firstNew_) visit(std::min(i, j), std::max(i, j));
  }

  std::vector<std::uint32_t> items_;
  std::vector<Box> itemBoxes_;  // boxes in items_ order
  std::vector<Node> nodes_;
  std::uint32_t firstNew_ = 0;
};

// Whether triangles @p t and @p u, whose boxes @p bt and @p bu meet, are known not to intersect
// because they touch across a plane z = c from either side and their corners on it cannot meet
// beyond the ones they share. This is the first test of trianglesIntersect(), which decides
// such pairs in that plane alone (z first, as here); it is repeated here before the call
// because on a CT surface it settles most candidates: a slab's triangles against those of the
// slabs above and below, which meet it at a shared corner or not at all. False: ask
// trianglesIntersect(). Precondition: every corner is finite (a NaN or an infinity gets the exact
// test's answer, whatever it is).
bool apartOnTheirPlane(std::span<const Vec3> positions, const Triangle& t, const Box& bt,
                       const Triangle& u, const Box& bu) {
  if (bt.hi.z() != bu.lo.z() && bu.hi.z() != bt.lo.z()) return false;
  const double c = bt.hi.z() == bu.lo.z() ? bt.hi.z() : bt.lo.z();
  // The corners on the plane, and the box of each part in it.
  std::array<PointId, 3> onT, onU;
  int nt = 0, nu = 0;
  Eigen::Vector2d tLo = Eigen::Vector2d::Constant(HUGE_VAL), tHi = -tLo, uLo = tLo, uHi = -tLo;
  for (int i = 0; i < 3; ++i) {
    if (const Vec3& p = positions[t[i]]; p.z() == c) {
      onT[nt++] = t[i];
      tLo = tLo.cwiseMin(p.head<2>());
      tHi = tHi.cwiseMax(p.head<2>());
    }
    if (const Vec3& p = positions[u[i]]; p.z() == c) {
      onU[nu++] = u[i];
      uLo = uLo.cwiseMin(p.head<2>());
      uHi = uHi.cwiseMax(p.head<2>());
    }
  }
  if (nt == 3 && nu == 3) return false;  // both in the plane: a 3D question
  if ((tHi.array() < uLo.array()).any() || (uHi.array() < tLo.array()).any()) return true;
  // The smaller part a face of the other (a shared corner or edge): they meet only there.
  const std::array<PointId, 3>& small = nt <= nu ? onT : onU;
  const std::array<PointId, 3>& large = nt <= nu ? onU : onT;
  const int ns = std::min(nt, nu), nl = std::max(nt, nu);
  for (int i = 0; i < ns; ++i)
    if (std::find(large.begin(), large.begin() + nl, small[i]) == large.begin() + nl) return false;
  return true;
}

}  // namespace

bool isDegenerate(std::span<const Vec3> positions, const Triangle& t) {
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return true;
  return collinear(positions[t[0]], positions[t[1]], positions[t[2]]);
}

std::vector<std::pair<std::size_t, std::size_t>> selfIntersectingPairs(
    std::span<const Vec3> positions, std::span<const Triangle> triangles, std::size_t firstNew) {
  // Each triangle's box, whether it has an area (an exact test) and whether its corners are
  // finite, in parallel.
  std::vector<Box> boxes(triangles.size(), Box{Vec3::Zero(), Vec3::Zero()});
  std::vector<char> degenerate(triangles.size()), finite(triangles.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, triangles.size()), [&](const auto& range) {
    for (std::size_t i = range.begin(); i < range.end(); ++i) {
      degenerate[i] = isDegenerate(positions, triangles[i]);
      if (degenerate[i]) continue;
      const Vec3 &a = positions[triangles[i][0]], &b = positions[triangles[i][1]],
                 &c = positions[triangles[i][2]];
      boxes[i] = {a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c)};
      finite[i] = a.allFinite() && b.allFinite() && c.allFinite();
    }
  });
  std::vector<std::uint32_t> live;
  live.reserve(triangles.size());
  for (std::size_t i = 0; i < triangles.size(); ++i)
    if (!degenerate[i]) live.push_back(static_cast<std::uint32_t>(i));
  // The pairs found, per thread (they are few: the exact test discards nearly every candidate).
  tbb::enumerable_thread_specific<std::vector<std::pair<std::size_t, std::size_t>>> found;
  const auto visit = [&positions, &triangles, &boxes, &finite, &found](std::uint32_t i,
                                                                       std::uint32_t j) {
    if (sameCorners(triangles[i], triangles[j])) return;
    if (finite[i] && finite[j] &&
        apartOnTheirPlane(positions, triangles[i], boxes[i], triangles[j], boxes[j]))
      return;
    if (trianglesIntersect(positions, triangles[i], triangles[j])) found.local().emplace_back(i, j);
  };
  // A few new triangles on a large surface (the sewing's repair rounds): a tree over the new
  // ones only, met by itself and then by each old triangle's box, instead of a tree over all.
  const auto fresh =
      static_cast<std::size_t>(live.end() - std::lower_bound(live.begin(), live.end(),
                                                             static_cast<std::uint32_t>(firstNew)));
  if (firstNew > 0 && 8 * fresh < live.size()) {
    const auto split = live.end() - static_cast<std::ptrdiff_t>(fresh);
    const BoxTree tree(boxes, std::vector<std::uint32_t>(split, live.end()));
    tree.overlappingPairs(visit);
    tbb::parallel_for(std::size_t{0}, static_cast<std::size_t>(split - live.begin()),
                      [&](std::size_t k) { tree.overlapping(boxes[live[k]], live[k], visit); });
  } else {
    const BoxTree tree(boxes, std::move(live), static_cast<std::uint32_t>(firstNew));
    tree.overlappingPairs(visit);
  }
  std::vector<std::pair<std::size_t, std::size_t>> result;
  for (const auto& part : found) result.insert(result.end(), part.begin(), part.end());
  std::sort(result.begin(), result.end());
  return result;
}

}  // namespace fm
