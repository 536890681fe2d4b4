#pragma once
/// @file TreeInvariants.h
/// Invariants every tetra-tree must satisfy, as GoogleTest assertion results, so that any test
/// (synthetic here, real CT data in the imaging tests) can check any tree:
///   EXPECT_TRUE(fm::test::partitionHolds(tree, cloud));
///   fm::test::expectTreeInvariants(tree, cloud);  // all of them
#include "core/tetratree/TetraTree.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace fm::test {

/// Structure and partition: node ranges nest and tile their parent, orderedPoints() is a
/// permutation, every point is in the leaf leafOf() names, every cone on its path contains it,
/// and (brute force, over every leaf, on up to `bruteForceBudget` point x leaf tests, then on an
/// even sample of the points) exactly one leaf cone contains it.
inline ::testing::AssertionResult partitionHolds(const TetraTree& tree, const PointCloud& cloud,
                                                 double bruteForceBudget = 5e7) {
  const std::size_t n = cloud.size();
  if (tree.pointCount() != n) {
    return ::testing::AssertionFailure()
           << "tree has " << tree.pointCount() << " points, cloud " << n;
  }
  const auto nodes = tree.nodes();
  if (nodes.empty() || nodes[0].pointBegin != 0 || nodes[0].pointEnd != n ||
      nodes[0].childCount != 8) {
    return ::testing::AssertionFailure() << "root must hold all points and have 8 cones";
  }
  std::vector<int> seen(n, 0);
  for (const PointId p : tree.orderedPoints()) {
    if (p >= n || seen[p]++ != 0) {
      return ::testing::AssertionFailure()
             << "orderedPoints() is no permutation (point " << p << ")";
    }
  }
  for (NodeId id = 0; id < nodes.size(); ++id) {
    const TetraNode& node = nodes[id];
    if (node.isLeaf()) continue;
    if (node.childCount != (id == kRootNode ? 8 : 4)) {
      return ::testing::AssertionFailure()
             << "node " << id << " has " << node.childCount << " children";
    }
    std::uint32_t next = node.pointBegin;
    for (int c = 0; c < node.childCount; ++c) {
      const TetraNode& child = nodes[node.firstChild + c];
      if (child.parent != id || child.level != node.level + 1 || child.childIndex != c ||
          child.pointBegin != next) {
        return ::testing::AssertionFailure()
               << "child " << c << " of node " << id << " does not nest";
      }
      next = child.pointEnd;
    }
    if (next != node.pointEnd) {
      return ::testing::AssertionFailure() << "children of node " << id << " do not tile it";
    }
  }
  const std::vector<NodeId> leaves = tree.leaves();
  for (const NodeId leaf : leaves) {
    for (const PointId p : tree.points(leaf)) {
      if (tree.leafOf(p) != leaf) {
        return ::testing::AssertionFailure()
               << "point " << p << " is in leaf " << leaf << " but leafOf says " << tree.leafOf(p);
      }
      const Vec3 d = tree.frame().toLocal(cloud[p].position);
      for (NodeId a = leaf; a != kRootNode; a = nodes[a].parent) {
        if (!nodes[a].cone.contains(d)) {
          return ::testing::AssertionFailure()
                 << "point " << p << " is outside cone " << a << " on its path";
        }
      }
    }
  }
  const double tests = static_cast<double>(n) * static_cast<double>(leaves.size());
  const std::size_t stride =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(tests / bruteForceBudget)));
  for (PointId p = 0; p < n; p += static_cast<PointId>(stride)) {
    const Vec3 d = tree.frame().toLocal(cloud[p].position);
    int holders = 0;
    for (const NodeId leaf : leaves) holders += nodes[leaf].cone.contains(d) ? 1 : 0;
    if (holders != 1) {
      return ::testing::AssertionFailure()
             << "point " << p << " is in " << holders << " leaf cones";
    }
  }
  return ::testing::AssertionSuccess();
}

/// Every cone's enveloping tetrahedron contains all its points (within toleranceMm), and its top
/// cover touches one of them (it is the smallest such cover).
inline ::testing::AssertionResult envelopesHold(const TetraTree& tree, const PointCloud& cloud,
                                                double toleranceMm = 1e-9) {
  const auto nodes = tree.nodes();
  for (NodeId id = 1; id < nodes.size(); ++id) {
    const EnvelopingTetrahedron& t = nodes[id].envelope;
    double highest = 0.0;
    for (const PointId p : tree.points(id)) {
      if (!t.contains(cloud[p].position, toleranceMm)) {
        return ::testing::AssertionFailure() << "point " << p << " is outside the enveloping "
                                             << "tetrahedron of node " << id;
      }
      highest = std::max(highest, t.axis.dot(cloud[p].position - t.apex));
    }
    if (std::abs(highest - t.height) > toleranceMm) {
      return ::testing::AssertionFailure() << "top cover of node " << id << " at " << t.height
                                           << " mm, highest point at " << highest << " mm";
    }
  }
  return ::testing::AssertionSuccess();
}

/// The root cones' solid angles sum to 4 pi and every split cone's children sum to it.
inline ::testing::AssertionResult solidAnglesAddUp(const TetraTree& tree, double tolerance = 1e-9) {
  const auto nodes = tree.nodes();
  for (NodeId id = 0; id < nodes.size(); ++id) {
    const TetraNode& node = nodes[id];
    if (node.isLeaf()) continue;
    double sum = 0.0;
    for (int c = 0; c < node.childCount; ++c) sum += nodes[node.firstChild + c].cone.solidAngle();
    const double whole = id == kRootNode ? 4.0 * std::numbers::pi : node.cone.solidAngle();
    if (std::abs(sum - whole) > tolerance) {
      return ::testing::AssertionFailure()
             << "children of node " << id << " span " << sum << " sr, the node " << whole << " sr";
    }
  }
  return ::testing::AssertionSuccess();
}

/// All invariants above, as EXPECT_TRUEs.
inline void expectTreeInvariants(const TetraTree& tree, const PointCloud& cloud) {
  EXPECT_TRUE(partitionHolds(tree, cloud));
  EXPECT_TRUE(envelopesHold(tree, cloud));
  EXPECT_TRUE(solidAnglesAddUp(tree));
}

}  // namespace fm::test
