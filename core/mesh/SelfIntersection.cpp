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

// A bounding-box hierarchy over the triangles, traversed against itself: every pair of
// triangles whose boxes overlap is met exactly once, whatever the spread of triangle sizes (a
// cap fan of long thin triangles next to fine slice strips made a uniform grid quadratic).
class BoxTree {
 public:
  /// Only pairs with at least one item >= @p firstNew are visited (0: every pair).
  BoxTree(const std::vector<Box>& boxes, std::vector<std::uint32_t> items,
          std::uint32_t firstNew = 0)
      : boxes_(boxes), items_(std::move(items)), firstNew_(firstNew) {
    centres_.resize(boxes.size());
    for (std::uint32_t i : items_) centres_[i] = (boxes[i].lo + boxes[i].hi) / 2;
    // No node at all for no items: an empty leaf would read as an inner node (count 0) and the
    // traversal would recurse into node 0 for ever (a soup of degenerate triangles only).
    if (items_.empty()) return;
    nodes_.reserve(2 * items_.size() / kLeafSize + 2);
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
    Box box{Vec3::Constant(HUGE_VAL), Vec3::Constant(-HUGE_VAL)};
    for (std::uint32_t k = first; k < first + count; ++k) {
      box = {box.lo.cwiseMin(boxes_[items_[k]].lo), box.hi.cwiseMax(boxes_[items_[k]].hi)};
    }
    nodes_[index].box = box;
    nodes_[index].fresh = false;
    for (std::uint32_t k = first; k < first + count && !nodes_[index].fresh; ++k)
      nodes_[index].fresh = items_[k] >= firstNew_;
    if (count <= kLeafSize) {
      nodes_[index].first = first;
      nodes_[index].count = count;
      return index;
    }
    int axis = 0;
    (box.hi - box.lo).maxCoeff(&axis);
    const auto begin = items_.begin() + first;
    std::nth_element(
        begin, begin + count / 2, begin + count,
        [&](std::uint32_t x, std::uint32_t y) { return centres_[x][axis] < centres_[y][axis]; });
    const std::uint32_t left = build(first, count / 2);
    const std::uint32_t right = build(first + count / 2, count - count / 2);
    nodes_[index].left = left;
    nodes_[index].right = right;
    return index;
  }

  template <typename Visit>
  void descend(std::uint32_t a, std::uint32_t b, Visit& visit) const {
    const Node &na = nodes_[a], &nb = nodes_[b];
    if (!na.fresh && !nb.fresh) return;
    if (a == b) {
      if (na.count > 0) {
        for (std::uint32_t i = na.first; i < na.first + na.count; ++i) {
          for (std::uint32_t j = i + 1; j < na.first + na.count; ++j)
            test(items_[i], items_[j], visit);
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
        for (std::uint32_t j = nb.first; j < nb.first + nb.count; ++j)
          test(items_[i], items_[j], visit);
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
  void test(std::uint32_t i, std::uint32_t j, Visit& visit) const {
    if (std::max(i, j) < firstNew_) return;
    if (boxes_[i].overlaps(boxes_[j])) visit(std::min(i, j), std::max(i, j));
  }

  const std::vector<Box>& boxes_;
  std::vector<std::uint32_t> items_;
  std::vector<Vec3> centres_;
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
  const BoxTree tree(boxes, std::move(live), static_cast<std::uint32_t>(firstNew));
  auto collector = [&](std::vector<std::pair<std::size_t, std::size_t>>& out) {
    return [&positions, &triangles, &out](std::uint32_t i, std::uint32_t j) {
      if (sameCorners(triangles[i], triangles[j])) return;
      if (trianglesIntersect(positions, triangles[i], triangles[j])) out.emplace_back(i, j);
    };
  };
  auto visit = collector(result);
  auto visitLeft = collector(leftResult);
  tree.overlappingPairs(visit, visitLeft);
  result.insert(result.end(), leftResult.begin(), leftResult.end());
  std::sort(result.begin(), result.end());
  return result;
}

}  // namespace fm
