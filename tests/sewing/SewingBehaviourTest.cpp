// What each sewing rule contributes, on stacks where the expected counts are known exactly.
#include "core/geometry/Error.h"
#include "core/mesh/Validate.h"
#include "core/sewing/MeshFragment.h"
#include "core/sewing/SewFragment.h"
#include "tests/sewing/ContourStacks.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace fm {
namespace {

TEST(Sewing, CylinderCapsAreTheOnlyFallbackLoopsWhenCapsAreOff) {
  const test::Stack stack = test::cylinder();
  MeshingOptions options;
  options.sewing.fillCaps = false;
  const FragmentMesh mesh = meshFragment(stack.cloud, options);
  EXPECT_EQ(2u, mesh.sewing.counts.fallbackLoops);
  EXPECT_EQ(0u, mesh.sewing.counts.steps(SewKind::Cap));
  EXPECT_TRUE(validate(stack.cloud, mesh.sewing.soup).valid());

  options.sewing.fallback = false;
  const FragmentMesh open = meshFragment(stack.cloud, options);
  // The two end contours stay open: every one of their edges is a boundary edge.
  const std::size_t perContour = stack.cloud.contourStart[1] - stack.cloud.contourStart[0];
  EXPECT_EQ(2 * perContour, countBoundaryEdges(open.sewing.soup.triangles));
  EXPECT_EQ(0u, open.sewing.counts.fallbackLoops);
}

TEST(Sewing, WithoutPatchesEveryTubeIsRingsAndCaps) {
  const test::Stack stack = test::cylinder();
  const TetraTree tree = TetraTree::build(stack.cloud);
  const SewingResult result = sewFragment(stack.cloud, tree, {});
  EXPECT_EQ(24u, result.counts.steps(SewKind::Ring));  // 25 slices
  EXPECT_EQ(2u, result.counts.steps(SewKind::Cap));
  EXPECT_EQ(0u, result.counts.fallbackLoops);
  EXPECT_TRUE(validate(stack.cloud, result.soup).valid());
}

TEST(Sewing, TorusSplitAndMergeAreSewnAsBranches) {
  const test::Stack stack = test::torus();
  const FragmentMesh mesh = meshFragment(stack.cloud);
  EXPECT_GE(mesh.sewing.counts.steps(SewKind::Branch), 2u);  // one split, one merge
  EXPECT_EQ(0u, mesh.sewing.counts.fallbackLoops);
  EXPECT_EQ(0, validate(stack.cloud, mesh.sewing.soup).euler);
}

TEST(Sewing, IsolatedPointsLeftToTheSewingStage) {
  // Without reclassification the cones keep their isolated runs; the seam chains must carry
  // those unsewn points.
  const test::Stack stack = test::shiftedCylinder();
  MeshingOptions options;
  options.tree.maxLeafPoints = 120;
  options.reclassifyIsolatedRuns = false;
  const FragmentMesh mesh = meshFragment(stack.cloud, options);
  EXPECT_GT(mesh.patchStats.isolatedRuns, 0u) << "the case must really have isolated points";
  const MeshReport r = validate(stack.cloud, mesh.sewing.soup);
  EXPECT_TRUE(r.valid());
  EXPECT_EQ(1u, r.components);
  EXPECT_EQ(stack.cloud.size(), r.vertices);
  EXPECT_EQ(0u, mesh.sewing.counts.fallbackLoops);
}

TEST(Sewing, StepsFollowThePostOrderAndSewBelowTheRoot) {
  const test::Stack stack = test::ellipsoid();
  MeshingOptions options;
  options.tree.maxLeafPoints = 250;
  const TetraTree tree = TetraTree::build(stack.cloud, options.tree);
  const FragmentMesh mesh = meshFragment(stack.cloud, options);
  std::vector<std::size_t> rank(tree.nodes().size());
  const std::vector<NodeId> order = tree.postOrder();
  for (std::size_t i = 0; i < order.size(); ++i) rank[order[i]] = i;
  std::size_t last = 0, belowRoot = 0;
  for (const SewStep& step : mesh.sewing.steps) {
    EXPECT_GE(rank[step.node], last) << toString(step.kind) << " at node " << step.node;
    last = rank[step.node];
    if (step.kind == SewKind::Seam && step.node != kRootNode) {
      ++belowRoot;
      EXPECT_LE(step.widthMm, options.sewing.maxGapMm);
      EXPECT_EQ(tree.node(step.node).level, step.level);
    }
  }
  EXPECT_GT(belowRoot, 0u) << "seams between sibling cones are sewn at their parent";
}

TEST(Sewing, RejectsBadOptionsAndNodes) {
  const test::Stack stack = test::cylinder();
  const TetraTree tree = TetraTree::build(stack.cloud);
  SewingOptions bad;
  bad.maxGapMm = 0;
  EXPECT_THROW(sewFragment(stack.cloud, tree, {}, bad), InputError);
  EXPECT_THROW(sewFragment(stack.cloud, tree, {LeafPatches{kRootNode, {}}}), InputError);
}

}  // namespace
}  // namespace fm
