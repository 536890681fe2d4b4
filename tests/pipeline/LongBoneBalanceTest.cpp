// Issue 3: on the long-bone phantom (its detail sits at the fragment ends), adaptive subdivision
// keeps the leaves balanced. Prints min / median / max points per leaf for each fragment.
// Issue 5: segmented from its noisy CT, every fragment is one closed piece.
#include "core/imaging/GridConversion.h"
#include "core/phantom/Phantom.h"
#include "core/pipeline/Pipeline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

namespace fm {
namespace {

/// The pipeline run on the long-bone phantom's CT, on its true labels or (@p truth false)
/// segmenting the CT.
void runOnLongBone(Pipeline& pipeline, const Phantom& phantom, bool truth,
                   const PipelineOptions& options) {
  Study study;
  study.ct = toItkImage(phantom.ct);
  pipeline.setStudy(study, truth ? toItkImage(phantom.truth) : nullptr);
  pipeline.setOptions(options);
  pipeline.run();
}

Phantom longBonePhantom() {
  PhantomOptions o;
  o.kind = PhantomKind::LongBone;
  return makePhantom(o);
}

TEST(LongBonePhantom, AdaptiveLeavesStayBalanced) {
  const Phantom phantom = longBonePhantom();
  PipelineOptions options;
  options.tree.maxLeafPoints = 400;  // small enough that every fragment is split adaptively
  Pipeline pipeline;
  runOnLongBone(pipeline, phantom, true, options);
  ASSERT_EQ(pipeline.pieces().size(), phantom.fragments.size());
  for (const auto& piece : pipeline.pieces()) {
    const TetraTree& tree = piece->tree();
    std::vector<std::size_t> sizes;
    for (NodeId leaf : tree.leaves())
      if (tree.node(leaf).pointCount() > 0) sizes.push_back(tree.node(leaf).pointCount());
    std::sort(sizes.begin(), sizes.end());
    ASSERT_FALSE(sizes.empty());
    const std::size_t median = sizes[sizes.size() / 2];
    std::printf(
        "longbone fragment %d: %zu points, %zu non-empty leaves, depth %d, points per leaf "
        "min/median/max %zu / %zu / %zu\n",
        piece->contours().label, piece->cloud().size(), sizes.size(), tree.depth(), sizes.front(),
        median, sizes.back());
    // No leaf holds more than the limit unless the depth limit stopped it, and the median leaf is
    // a fair share of the limit: the dense ends were split further than the shaft.
    for (NodeId leaf : tree.leaves()) {
      if (tree.node(leaf).level < options.tree.maxDepth) {
        EXPECT_LE(tree.node(leaf).pointCount(), options.tree.maxLeafPoints);
      }
    }
    EXPECT_GE(median * 10, options.tree.maxLeafPoints);
  }
}

TEST(LongBonePhantom, SegmentedFromItsCtEachFragmentIsOneClosedPiece) {
  // What `fragmesh-cli mesh phantom:longbone` meshes. The largest fragment's slice at the start
  // of the epiphysis is a ring around a cavity that opens to the outside, with bone islands in
  // it, under the full disk of the next slice: the cavity's ceiling is left to the fallback,
  // whose least-area triangulation laid strips through the islands (322 crossing pairs, three
  // pieces). The ceiling is now ear-clipped in projection with the islands as holes. Where the
  // cavity has bone on the slice below too it is a slot one slice thin, whose floor and ceiling
  // fall in one plane (4 crossing pairs): that slot was filled (52 voxels) and the piece meshed
  // again. Since saddles may be bridged under a bar of one contour (December 2026) the first
  // sewing is valid and no slot is filled.
  Pipeline pipeline;
  runOnLongBone(pipeline, longBonePhantom(), false, {});
  ASSERT_FALSE(pipeline.pieces().empty());
  for (std::size_t i = 0; i < pipeline.pieces().size(); ++i) {
    const FragmentMesher& piece = *pipeline.pieces()[i];
    const MeshReport& r = piece.report();
    std::printf(
        "longbone piece %zu (label %d): %zu points, %zu vertices, %zu components, %zu "
        "crossing pairs\n",
        i, piece.contours().label, piece.cloud().size(), r.vertices, r.components,
        r.selfIntersections);
    EXPECT_TRUE(r.closed);
    EXPECT_TRUE(r.manifold);
    EXPECT_TRUE(r.outward);
    EXPECT_EQ(1u, r.components);
    EXPECT_EQ(0u, r.verticesOffContours);
    EXPECT_EQ(0u, r.selfIntersections);
    EXPECT_TRUE(r.valid());
    if (i == 0) {
      // The largest fragment: every contour point is a vertex.
      EXPECT_EQ(piece.cloud().size(), r.vertices);
      EXPECT_EQ(piece.contours().voxels, pipeline.mask(i).voxels);
    }
    EXPECT_EQ(0, piece.contours().slotVoxelsFilled);
  }
  // A run with nothing changed re-meshes nothing.
  std::vector<const FragmentMesher*> before;
  for (const auto& piece : pipeline.pieces()) before.push_back(piece.get());
  const std::size_t sewn = pipeline.pieces()[0]->runs()[index(Stage::Sewing)];
  pipeline.run();
  for (std::size_t i = 0; i < before.size(); ++i) EXPECT_EQ(before[i], pipeline.pieces()[i].get());
  EXPECT_EQ(sewn, pipeline.pieces()[0]->runs()[index(Stage::Sewing)]);
}

}  // namespace
}  // namespace fm
