#include "core/mesh/TriangleTree.h"

#include "core/geometry/Error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fm {
namespace {

constexpr std::uint32_t kLeafSize = 4;

Vec3 closestOnSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 == 0) return a;
  const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return a + t * ab;
}

double boxDistance2(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  const Vec3 d = (lo - p).cwiseMax(p - hi).cwiseMax(Vec3::Zero());
  return d.squaredNorm();
}

}  // namespace

Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  const double denom = va + vb + vc;
  if (!(denom > 0)) {
    // Collinear corners: the triangle is its three sides.
    const Vec3 candidates[3] = {closestOnSegment(p, a, b), closestOnSegment(p, b, c),
                                closestOnSegment(p, c, a)};
    return *std::min_element(std::begin(candidates), std::end(candidates),
                             [&](const Vec3& x, const Vec3& y) {
                               return (x - p).squaredNorm() < (y - p).squaredNorm();
                             });
  }
  return a + ab * (vb / denom) + ac * (vc / denom);
}

TriangleTree::TriangleTree(std::span<const Vec3> positions, std::span<const Triangle> triangles)
    : positions_(positions), triangles_(triangles) {
  if (triangles.empty()) throw InputError("distance query against a surface with no triangles");
  order_.resize(triangles.size());
  centroids_.resize(triangles.size());
  for (std::uint32_t i = 0; i < triangles.size(); ++i) {
    order_[i] = i;
    const Triangle& t = triangles[i];
    centroids_[i] = (positions[t[0]] + positions[t[1]] + positions[t[2]]) / 3.0;
  }
  nodes_.reserve(2 * triangles.size() / kLeafSize + 2);
  build(0, static_cast<std::uint32_t>(triangles.size()));
}

std::uint32_t TriangleTree::build(std::uint32_t first, std::uint32_t count) {
  const auto index = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back({});
  Vec3 lo = Vec3::Constant(HUGE_VAL), hi = Vec3::Constant(-HUGE_VAL);
  for (std::uint32_t i = first; i < first + count; ++i) {
    for (PointId v : triangles_[order_[i]]) {
      lo = lo.cwiseMin(positions_[v]);
      hi = hi.cwiseMax(positions_[v]);
    }
  }
  nodes_[index].lo = lo;
  nodes_[index].hi = hi;
  if (count <= kLeafSize) {
    nodes_[index].first = first;
    nodes_[index].count = count;
    return index;
  }
  // Median split of the centroids along the box's longest side.
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const auto begin = order_.begin() + first, middle = begin + count / 2, end = begin + count;
  std::nth_element(begin, middle, end, [&](std::uint32_t x, std::uint32_t y) {
    return centroids_[x][axis] < centroids_[y][axis];
  });
  const std::uint32_t left = build(first, count / 2);
  const std::uint32_t right = build(first + count / 2, count - count / 2);
  nodes_[index].left = left;
  nodes_[index].right = right;
  return index;
}

TriangleTree::Hit TriangleTree::nearest(const Vec3& p) const {
  Hit best;
  double best2 = std::numeric_limits<double>::infinity();
  std::vector<std::uint32_t> stack{0};
  while (!stack.empty()) {
    const Node& node = nodes_[stack.back()];
    stack.pop_back();
    if (boxDistance2(p, node.lo, node.hi) >= best2) continue;
    if (node.count > 0) {
      for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
        const Triangle& t = triangles_[order_[i]];
        const Vec3 q =
            closestPointOnTriangle(p, positions_[t[0]], positions_[t[1]], positions_[t[2]]);
        const double d2 = (q - p).squaredNorm();
        if (d2 < best2) {
          best2 = d2;
          best.point = q;
          best.triangle = order_[i];
        }
      }
      continue;
    }
    // Nearer child last, so it is popped first and tightens the bound early.
    const double dl = boxDistance2(p, nodes_[node.left].lo, nodes_[node.left].hi);
    const double dr = boxDistance2(p, nodes_[node.right].lo, nodes_[node.right].hi);
    if (dl < dr) {
      stack.push_back(node.right);
      stack.push_back(node.left);
    } else {
      stack.push_back(node.left);
      stack.push_back(node.right);
    }
  }
  best.distance = std::sqrt(best2);
  return best;
}

}  // namespace fm
