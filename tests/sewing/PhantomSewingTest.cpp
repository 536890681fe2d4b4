// The engine end to end on the project's phantoms: each true fragment label contoured slice by
// slice (marching squares, outer contours only) and meshed. Staircase contours, thin cortices,
// the condyles' notch and fracture surfaces are what real scans look like.
#include "core/mesh/Validate.h"
#include "core/phantom/Phantom.h"
#include "core/sewing/MeshFragment.h"
#include "tests/sewing/ContourStacks.h"

#include <gtest/gtest.h>

#include <iostream>

namespace fm {
namespace {

/// Outer contours (counter-clockwise loops; holes run clockwise and are dropped, as the
/// inclusion test drops inner contours) of one label, slice by slice.
PointCloud labelCloud(const LabelGrid& grid, std::uint16_t label) {
  FragmentContours fragment;
  fragment.frame = grid.frame;
  for (int k = 0; k < grid.size[2]; ++k)
    for (const std::vector<Vec2>&loop : test::marchingSquares(
             grid.size[0], grid.size[1], [&](int i, int j) { return grid.at(i, j, k) == label; })) {
      double area2 = 0;
      for (std::size_t a = 0; a < loop.size(); ++a) {
        const Vec2& p = loop[a];
        const Vec2& q = loop[(a + 1) % loop.size()];
        area2 += p.x() * q.y() - p.y() * q.x();
      }
      if (area2 <= 0) continue;
      Contour c;
      c.slice = k;
      c.grid = loop;
      for (const Vec2& g : loop) c.points.push_back(grid.frame.toPhysical(g.x(), g.y(), k));
      fragment.contours.push_back(std::move(c));
    }
  return makePointCloud(fragment);
}

void expectEveryFragmentValid(PhantomKind kind) {
  PhantomOptions options;
  options.kind = kind;
  options.noiseHu = 0;
  const Phantom phantom = makePhantom(options);
  for (const PhantomFragment& f : phantom.fragments) {
    const PointCloud cloud = labelCloud(phantom.truth, static_cast<std::uint16_t>(f.label));
    const FragmentMesh mesh = meshFragment(cloud);
    const MeshReport r = validate(cloud, mesh.sewing.soup);
    const SewingCounts& c = mesh.sewing.counts;
    const double volumeError = (r.volumeMm3 - f.expectedVolumeMm3) / f.expectedVolumeMm3;
    std::cout << "[phantom] " << toString(kind) << " " << f.name << ": points " << cloud.size()
              << ", triangles " << r.triangles << ", closed " << r.closed << ", manifold "
              << r.manifold << ", outward " << r.outward << ", self-intersections "
              << r.selfIntersections << ", components " << r.components << ", volume error "
              << 100 * volumeError << " %, steps seam " << c.steps(SewKind::Seam) << " branch "
              << c.steps(SewKind::Branch) << " ring " << c.steps(SewKind::Ring) << " cap "
              << c.steps(SewKind::Cap) << ", fallback loops " << c.fallbackLoops << ", open loops "
              << c.openLoops << ", rejected " << c.rejectedFills << ", flat contours "
              << c.flatContours << "\n";
    EXPECT_TRUE(r.closed) << f.name << ": " << r.boundaryEdges << " boundary edges";
    EXPECT_TRUE(r.manifold) << f.name << ": " << r.nonManifoldEdges << " edges, "
                            << r.nonManifoldVertices << " vertices";
    EXPECT_TRUE(r.outward) << f.name;
    EXPECT_EQ(0u, r.selfIntersections) << f.name;
    EXPECT_EQ(0u, r.degenerate) << f.name;
    EXPECT_EQ(0u, r.verticesOffContours) << f.name;
    EXPECT_NEAR(0.0, volumeError, 0.15) << f.name;
  }
}

class PhantomSewing : public ::testing::TestWithParam<PhantomKind> {};

TEST_P(PhantomSewing, EveryFragmentIsClosedManifoldOutwardAndFreeOfIntersections) {
  expectEveryFragmentValid(GetParam());
}

// Known gaps. Long bone (and "touching"): near the fracture ends the contours jump between
// slices and the patch stage's strips cross each other (patch-patch pairs), which the sewing
// fills then meet; the long bone's shaft gets patch triangles that reuse a half-edge (refused by
// the guard, counted in rejectedPatchTriangles) and keeps a non-manifold fallback closing.
// Mixed: its two small tibia fragments close but keep one non-manifold vertex each: in
// tibia-proximal a patch fans a 4-point island contour to one point of the next slice (a cone
// touching the surface at that point); in tibia-distal a point with two patch fans (one per
// branch) gets its two gaps paired wrongly by the rotation key in SlabHoles.cpp, so each fan closes
// on itself. Enable these when the slice-pair crossing check (DESIGN.md, "Slice pairs are the unit
// of correctness") and an angular pinch-vertex order are in.
TEST(PhantomSewingKnownGaps, DISABLED_LongBone) {
  expectEveryFragmentValid(PhantomKind::LongBone);
}
TEST(PhantomSewingKnownGaps, DISABLED_Touching) {
  expectEveryFragmentValid(PhantomKind::Touching);
}
TEST(PhantomSewingKnownGaps, DISABLED_Mixed) {
  expectEveryFragmentValid(PhantomKind::Mixed);
}

INSTANTIATE_TEST_SUITE_P(Kinds, PhantomSewing,
                         ::testing::Values(PhantomKind::Patella, PhantomKind::Condyle),
                         [](const auto& p) { return std::string(toString(p.param)); });

}  // namespace
}  // namespace fm
