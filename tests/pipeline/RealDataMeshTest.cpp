// The meshing engine on real CT (../shared/data): every piece of every ground-truth label of the
// fractured pelves. Skips with a message naming the folder when the data is absent.
#include "core/imaging/ImageIO.h"
#include "core/pipeline/Pipeline.h"
#include "tests/tetratree/TreeInvariants.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

namespace fm {
namespace {
namespace fs = std::filesystem;

fs::path dataDir() {
  return fs::path(FRAGMESH_DATA_DIR);
}

class PelvisMesh : public ::testing::TestWithParam<std::string> {};

TEST_P(PelvisMesh, EveryPieceIsMeshedOnItsContourPoints) {
  const fs::path ct = dataDir() / "pelvis-fracture" / (GetParam() + "_ct.nii.gz");
  if (!fs::exists(ct))
    GTEST_SKIP() << "real data not found: " << ct << " (see ../shared/data/README.md)";
  Study study = loadStudy(ct);
  auto labels = loadLabelMap(dataDir() / "pelvis-fracture" / (GetParam() + "_labels.nii.gz"),
                             study.ct.GetPointer());
  Pipeline pipeline;
  pipeline.setStudy(std::move(study), labels);
  pipeline.run();
  ASSERT_FALSE(pipeline.pieces().empty());
  const auto spacing = pipeline.labels()->GetSpacing();
  const double voxelMm3 = spacing[0] * spacing[1] * spacing[2];
  std::size_t large = 0, valid = 0, crossings = 0;
  for (const auto& piece : pipeline.pieces()) {
    const FragmentMesher& m = *piece;
    SCOPED_TRACE("label " + std::to_string(m.contours().label) + " piece " +
                 std::to_string(m.contours().piece));
    // The tetra-tree partitions the real points and its envelopes hold them (issue 3).
    EXPECT_TRUE(test::partitionHolds(m.tree(), m.cloud(), 2e7));
    EXPECT_TRUE(test::envelopesHold(m.tree(), m.cloud()));
    const MeshReport& r = m.report();
    std::printf(
        "%s label %2d piece %d: %6zu points %7zu triangles closed %d manifold %d outward %d "
        "self %zu components %zu off %zu volume %.1f cm3 fallback %zu\n",
        GetParam().c_str(), m.contours().label, m.contours().piece, m.cloud().size(), r.triangles,
        r.closed, r.manifold, r.outward, r.selfIntersections, r.components, r.verticesOffContours,
        r.volumeMm3 / 1000, m.sewing().counts.fallbackLoops);
    // Patches are manifold pieces of surface (issue 4): no edge in three patch triangles.
    EXPECT_EQ(m.patchStats().nonManifoldEdges, 0u);
    EXPECT_EQ(m.patchStats().misorientedEdges, 0u);
    // One vertex = one contour point, for life: nothing moved, nothing added.
    EXPECT_EQ(r.verticesOffContours, 0u);
    EXPECT_EQ(r.coincidentVertices, 0u);
    EXPECT_EQ(r.degenerate, 0u);
    EXPECT_EQ(r.duplicates, 0u);
    if (double(m.contours().voxels) * voxelMm3 >= 1000.0) {
      EXPECT_TRUE(r.closed);
      EXPECT_TRUE(r.manifold) << r.nonManifoldEdges << " edges, " << r.nonManifoldVertices
                              << " vertices";
      EXPECT_GT(r.volumeMm3, 0.0);
      ++large;
      if (r.closed && r.manifold && r.outward && r.selfIntersections == 0) ++valid;
      crossings += r.selfIntersections;
    }
  }
  // Measured with the sewing repair (2026-12-13): 001 has 3 of its 4 large pieces valid (the
  // sacrum-side label 1 keeps 27 crossing pairs in saddle fills), 002 4 of 5 (label 1: 60).
  // These bounds catch a regression; raise them as the remaining saddles are solved.
  std::printf("%s: %zu of %zu large pieces valid, %zu crossing pairs\n", GetParam().c_str(), valid,
              large, crossings);
  EXPECT_GE(valid + 1, large) << "at most one large piece may still have crossings";
  EXPECT_LE(crossings, 100u);
}

INSTANTIATE_TEST_SUITE_P(RealData, PelvisMesh, ::testing::Values("001", "002"));

// The abdomen CT (3 mm voxels) segmented from HU: coarse slices make contours change much from
// one slice to the next, the hardest input for slice-to-slice sewing.
TEST(RealData, AbdomenFromHuPiecesAreClosedAndManifold) {
  const fs::path ct = dataDir() / "abdomen-ct" / "abdomen_3mm_ct.nii.gz";
  if (!fs::exists(ct))
    GTEST_SKIP() << "real data not found: " << ct << " (see ../shared/data/README.md)";
  Pipeline pipeline;
  pipeline.setStudy(loadStudy(ct));
  pipeline.run();
  ASSERT_GE(pipeline.pieces().size(), 10u);
  const auto spacing = pipeline.labels()->GetSpacing();
  const double voxelMm3 = spacing[0] * spacing[1] * spacing[2];
  std::size_t large = 0, closed = 0, valid = 0, flatDropped = 0;
  for (const auto& piece : pipeline.pieces()) {
    const FragmentMesher& m = *piece;
    SCOPED_TRACE("label " + std::to_string(m.contours().label));
    const MeshReport& r = m.report();
    EXPECT_EQ(r.verticesOffContours, 0u);
    EXPECT_EQ(r.degenerate, 0u);
    EXPECT_EQ(r.duplicates, 0u);
    flatDropped += m.sewing().counts.flatPiecesDropped;
    if (double(m.contours().voxels) * voxelMm3 < 1000.0) continue;
    ++large;
    EXPECT_TRUE(r.manifold);
    closed += r.closed;
    valid += r.closed && r.manifold && r.outward && r.selfIntersections == 0;
  }
  // Measured (2026-12-13): 16 large pieces, all closed and manifold, 8 valid; taking out
  // dangling flat caps (8 of them) made labels 3, 4, 8 and 11 close.
  std::printf("abdomen: %zu large pieces, %zu closed, %zu valid; %zu flat pieces dropped\n", large,
              closed, valid, flatDropped);
  EXPECT_EQ(closed, large);
  EXPECT_GE(valid, 5u);
}

}  // namespace
}  // namespace fm
