// The paper (§3) found the tetra-tree classifies long bones unevenly: the detail is at the ends.
// Adaptive subdivision must fix that; this test measures it against uniform subdivision.
#include "core/tetratree/TetraTree.h"

#include "tests/tetratree/SyntheticClouds.h"
#include "tests/tetratree/TreeInvariants.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace fm {
namespace {

struct LeafStats {
  std::size_t leaves = 0, empty = 0, min = 0, median = 0, max = 0;
  int depth = 0;
};

/// Points per leaf over the non-empty leaves (empty leaves are counted apart: they hold nothing
/// to triangulate, and a split cone often has an empty corner child).
LeafStats statsOf(const TetraTree& tree) {
  std::vector<std::size_t> counts;
  LeafStats s;
  for (const NodeId leaf : tree.leaves()) {
    ++s.leaves;
    const std::size_t n = tree.node(leaf).pointCount();
    if (n == 0) {
      ++s.empty;
    } else {
      counts.push_back(n);
    }
  }
  std::sort(counts.begin(), counts.end());
  s.min = counts.front();
  s.median = counts[counts.size() / 2];
  s.max = counts.back();
  s.depth = tree.depth();
  return s;
}

std::ostream& operator<<(std::ostream& o, const LeafStats& s) {
  return o << s.leaves << " leaves (" << s.empty << " empty), depth " << s.depth
           << ", points per non-empty leaf min/median/max " << s.min << "/" << s.median << "/"
           << s.max;
}

TEST(LongBoneBalance, AdaptiveLeavesAreBalanced) {
  const PointCloud bone = test::longBone();       // 300 slices, ~0.7 mm point spacing
  const TetraTree tree = TetraTree::build(bone);  // default options
  const LeafStats adaptive = statsOf(tree);

  // A uniform tree, split everywhere down to the depth the adaptive tree reached on average.
  TetraTreeOptions uniformOptions;
  uniformOptions.maxLeafPoints = 0;
  uniformOptions.maxDepth = 3;
  const LeafStats uniform = statsOf(TetraTree::build(bone, uniformOptions));

  std::cout << "long bone, " << bone.size() << " points\n  adaptive (defaults): " << adaptive
            << "\n  uniform (depth 3):   " << uniform << "\n";
  RecordProperty("adaptive_min", static_cast<int>(adaptive.min));
  RecordProperty("adaptive_median", static_cast<int>(adaptive.median));
  RecordProperty("adaptive_max", static_cast<int>(adaptive.max));

  test::expectTreeInvariants(tree, bone);
  ASSERT_LT(adaptive.depth, tree.options().maxDepth);  // so maxLeafPoints alone decided
  EXPECT_LE(adaptive.max, tree.options().maxLeafPoints);
  // Uniform subdivision piles the ends' points into few cones; adaptive evens them out.
  // Where the splitting went: cones looking at the ends (axis within 45 degrees of the long axis,
  // principal axis x) against those looking at the shaft.
  double endLevels = 0, shaftLevels = 0;
  int ends = 0, shafts = 0;
  for (const NodeId leaf : tree.leaves()) {
    const double along = std::abs(tree.node(leaf).envelope.axis.dot(tree.frame().axes.col(0)));
    (along > std::sqrt(0.5) ? endLevels : shaftLevels) += tree.node(leaf).level;
    ++(along > std::sqrt(0.5) ? ends : shafts);
  }
  std::cout << "  mean leaf level: " << endLevels / ends << " towards the ends (" << ends
            << " leaves), " << shaftLevels / shafts << " towards the shaft (" << shafts
            << " leaves)\n";
  EXPECT_GT(endLevels / ends, shaftLevels / shafts + 1.0);

  const double adaptiveSpread = static_cast<double>(adaptive.max) / adaptive.median;
  const double uniformSpread = static_cast<double>(uniform.max) / uniform.median;
  // A split quarters a cone's points at best, so max/median near 4 is as even as splitting gets.
  EXPECT_LT(adaptiveSpread, 6.0);
  EXPECT_GT(uniformSpread, 10.0 * adaptiveSpread);
}

}  // namespace
}  // namespace fm
