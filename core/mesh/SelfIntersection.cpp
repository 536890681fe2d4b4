#include "core/mesh/SelfIntersection.h"

#include "core/mesh/Predicates.h"
#include "core/mesh/TriangleIntersection.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <thread>

namespace fm {
namespace {

struct Box {
  Vec3 lo, hi;
  bool overlaps(const Box& o) const {
    return (lo.array() <= o.hi.array()).all() && (o.lo.array() <= hi.array()).all();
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
    for (std::size_t k = 0; k < items.size(); ++k) {
      const Box& b = boxes[items[k]];
      const Vec3 q = (b.lo + b.hi - 2 * all.lo).cwiseProduct(scale);
      keyed[k] = {
          spreadBits(cell(q.x())) | spreadBits(cell(q.y())) << 1 | spreadBits(cell(q.z())) << 2,
          items[k]};
    }
    std::sort(keyed.begin(), keyed.end());
    items_.resize(keyed.size());
    itemBoxes_.resize(keyed.size());
    for (std::size_t k = 0; k < keyed.size(); ++k) {
      items_[k] = keyed[k].second;
      itemBoxes_[k] = boxes[keyed[k].second];
    }
    nodes_.reserve(items_.size() / 2 + 2);
    build(0, static_cast<std::uint32_t>(items_.size()));
  }

  /// Calls @p visit(i, j) for every pair of items whose boxes overlap, each pair once. On a
  /// large tree the pairs within the root's left child go to @p visitLeft on a second thread
  /// (about half the work: the pairs across the root's split are few), the rest to @p visit.
  template <typename Visit, typename VisitLeft>
  void overlappingPairs(Visit& visit, VisitLeft& visitLeft) const {
    if (nodes_.empty()) return;
    const Node& root = nodes_[0];
    constexpr std::size_t kParallelItems = 4096;
    if (root.count > 0 || items_.size() < kParallelItems ||
        std::thread::hardware_concurrency() < 2) {
      descend(0, 0, visit);
      return;
    }
    std::thread left([&] { descend(root.left, root.left, visitLeft); });
    descend(root.right, root.right, visit);
    descend(root.left, root.right, visit);
    left.join();
  }

  /// Calls @p visit(item, i) for every item i whose box overlaps @p box (an item outside the
  /// tree). A stack walk: queries from many threads or loops need no recursion.
  template <typename Visit>
  void overlapping(const Box& box, std::uint32_t item, Visit& visit) const {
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
  void descend(std::uint32_t a, std::uint32_t b, Visit& visit) const {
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
      for (std::uint32_t i = na.first; i < na.first + na.count; ++i) {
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
  void test(std::uint32_t k, std::uint32_t m, Visit& visit) const {  // positions in items_
    const std::uint32_t i = items_[k], j = items_[m];
    if (std::max(i, j) < firstNew_) return;
    if (itemBoxes_[k].overlaps(itemBoxes_[m])) visit(std::min(i, j), std::max(i, j));
  }

  std::vector<std::uint32_t> items_;
  std::vector<Box> itemBoxes_;  // boxes in items_ order
  std::vector<Node> nodes_;
  std::uint32_t firstNew_ = 0;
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
    std::span<const Vec3> positions, std::span<const Triangle> triangles, std::size_t firstNew) {
  std::vector<std::uint32_t> live;
  std::vector<Box> boxes(triangles.size(), Box{Vec3::Zero(), Vec3::Zero()});
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    if (isDegenerate(positions, triangles[i])) continue;
    const Vec3 &a = positions[triangles[i][0]], &b = positions[triangles[i][1]],
               &c = positions[triangles[i][2]];
    boxes[i] = {a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c)};
    live.push_back(static_cast<std::uint32_t>(i));
  }
  std::vector<std::pair<std::size_t, std::size_t>> result, leftResult;
  auto collector = [&](std::vector<std::pair<std::size_t, std::size_t>>& out) {
    return [&positions, &triangles, &out](std::uint32_t i, std::uint32_t j) {
      if (sameCorners(triangles[i], triangles[j])) return;
      if (trianglesIntersect(positions, triangles[i], triangles[j])) out.emplace_back(i, j);
    };
  };
  auto visit = collector(result);
  auto visitLeft = collector(leftResult);
  // A few new triangles on a large surface (the sewing's repair rounds): a tree over the new
  // ones only, met by itself and then by each old triangle's box, instead of a tree over all.
  const auto fresh =
      static_cast<std::size_t>(live.end() - std::lower_bound(live.begin(), live.end(),
                                                             static_cast<std::uint32_t>(firstNew)));
  if (firstNew > 0 && 8 * fresh < live.size()) {
    const auto split = live.end() - static_cast<std::ptrdiff_t>(fresh);
    const BoxTree tree(boxes, std::vector<std::uint32_t>(split, live.end()));
    tree.overlappingPairs(visit, visitLeft);
    for (auto it = live.begin(); it != split; ++it) tree.overlapping(boxes[*it], *it, visit);
  } else {
    const BoxTree tree(boxes, std::move(live), static_cast<std::uint32_t>(firstNew));
    tree.overlappingPairs(visit, visitLeft);
  }
  result.insert(result.end(), leftResult.begin(), leftResult.end());
  std::sort(result.begin(), result.end());
  return result;
}

}  // namespace fm
