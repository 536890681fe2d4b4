// Invariants of meshFragment over analytic contour stacks: closed, manifold, outward, no
// self-intersections, one component, contour points only, volume near the solid's.
#include "core/mesh/Validate.h"
#include "core/sewing/MeshFragment.h"
#include "tests/sewing/ContourStacks.h"
#include "tests/sewing/StepLog.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace fm {
namespace {

struct Case {
  test::Stack (*make)();
  long euler;  ///< 2 for a sphere-like solid, 0 for the torus
};

class MeshFragmentStacks : public ::testing::TestWithParam<Case> {};

void expectValid(const test::Stack& stack, const FragmentMesh& mesh, long euler) {
  const MeshReport r = validate(stack.cloud, mesh.sewing.soup);
  const SewingCounts& c = mesh.sewing.counts;
  const double volumeError = (r.volumeMm3 - stack.volumeMm3) / stack.volumeMm3;
  std::cout << "[stack] " << stack.name << ": points " << stack.cloud.size() << ", leaves "
            << mesh.leaves << ", patches " << mesh.clusters << ", triangles " << r.triangles
            << " (patch " << c.triangles(SewKind::Patch) << ", seam " << c.triangles(SewKind::Seam)
            << ", branch " << c.triangles(SewKind::Branch) << ", ring "
            << c.triangles(SewKind::Ring) << ", cap " << c.triangles(SewKind::Cap) << ", fallback "
            << c.triangles(SewKind::Fallback) << "), closed " << r.closed << ", manifold "
            << r.manifold << ", outward " << r.outward << ", self-intersections "
            << r.selfIntersections << ", components " << r.components << ", euler " << r.euler
            << ", volume error " << 100 * volumeError << " %, fallback loops " << c.fallbackLoops
            << ", open loops " << c.openLoops << ", rejected fills " << c.rejectedFills
            << ", deferred gaps " << c.deferredGaps << ", isolated runs "
            << mesh.patchStats.isolatedRuns << ", absorbed runs " << mesh.patchStats.absorbedRuns
            << "\n";
  EXPECT_TRUE(r.closed) << r.boundaryEdges << " boundary edges";
  EXPECT_TRUE(r.manifold) << r.nonManifoldEdges << " non-manifold edges, " << r.nonManifoldVertices
                          << " non-manifold vertices";
  EXPECT_TRUE(r.outward) << r.inconsistentEdges << " inconsistent edges, volume " << r.volumeMm3;
  EXPECT_EQ(0u, r.degenerate);
  EXPECT_EQ(0u, r.duplicates);
  EXPECT_TRUE(r.selfIntersectionsChecked);
  EXPECT_EQ(0u, r.selfIntersections);
  EXPECT_EQ(1u, r.components);
  EXPECT_EQ(euler, r.euler);
  EXPECT_EQ(0u, r.verticesOffContours);
  EXPECT_EQ(stack.cloud.size(), r.vertices) << "every contour point is a vertex";
  EXPECT_NEAR(0.0, volumeError, 0.03);
  EXPECT_EQ(0u, c.openLoops);
}

TEST_P(MeshFragmentStacks, ClosedManifoldOutwardDefaultTree) {
  const test::Stack stack = GetParam().make();
  expectValid(stack, meshFragment(stack.cloud), GetParam().euler);
}

TEST_P(MeshFragmentStacks, ClosedManifoldOutwardDeepTree) {
  const test::Stack stack = GetParam().make();
  MeshingOptions options;
  options.tree.maxLeafPoints = 250;  // several levels: seams meet at inner nodes, not the root
  expectValid(stack, meshFragment(stack.cloud, options), GetParam().euler);
}

TEST_P(MeshFragmentStacks, StepLogReplaysAndUndoes) {
  const test::Stack stack = GetParam().make();
  MeshingOptions options;
  options.tree.maxLeafPoints = 250;
  const SewingResult result = meshFragment(stack.cloud, options).sewing;
  test::expectStepLogReplays(result);
  // Caps and the fallback run at the root, after the hierarchy.
  std::size_t caps = 0;
  for (const SewStep& step : result.steps) {
    if (step.kind == SewKind::Cap) ++caps;
    if (step.kind == SewKind::Cap || step.kind == SewKind::Fallback) {
      EXPECT_EQ(kRootNode, step.node);
    }
  }
  EXPECT_GE(caps, 2u) << "the first and the last slice are capped";
}

INSTANTIATE_TEST_SUITE_P(Stacks, MeshFragmentStacks,
                         ::testing::Values(Case{test::cylinder, 2}, Case{test::sphere, 2},
                                           Case{test::ellipsoid, 2}, Case{test::torus, 0},
                                           Case{test::cShape, 2}, Case{test::shiftedCylinder, 2},
                                           Case{test::mirroredCylinder, 2},
                                           Case{test::voxelSphere, 2}, Case{test::voxelTorus, 0},
                                           Case{test::voxelC, 2}));

}  // namespace
}  // namespace fm
