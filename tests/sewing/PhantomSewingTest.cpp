// The engine end to end on the project's phantoms: each true fragment label contoured slice by
// slice (marching squares, outer contours only) and meshed. Staircase contours, thin cortices,
// the condyles' notch and fracture surfaces are what real scans look like.
#include "core/geometry/Error.h"
#include "core/mesh/Validate.h"
#include "core/phantom/Phantom.h"
#include "core/sewing/MeshFragment.h"
#include "tests/sewing/ContourStacks.h"
#include "tests/sewing/StepLog.h"

#include <gtest/gtest.h>

#include <atomic>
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

/// The phantom of @p kind without CT noise (its true labels are what is contoured).
Phantom noiselessPhantom(PhantomKind kind) {
  PhantomOptions options;
  options.kind = kind;
  options.noiseHu = 0;
  return makePhantom(options);
}

void expectEveryFragmentValid(PhantomKind kind) {
  const Phantom phantom = noiselessPhantom(kind);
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
              << c.flatContours << ", repair rounds " << c.repairRounds << " ("
              << c.repairedTriangles << " triangles re-tiled)\n";
    EXPECT_TRUE(r.closed) << f.name << ": " << r.boundaryEdges << " boundary edges";
    EXPECT_TRUE(r.manifold) << f.name << ": " << r.nonManifoldEdges << " edges, "
                            << r.nonManifoldVertices << " vertices";
    EXPECT_TRUE(r.outward) << f.name;
    EXPECT_EQ(0u, r.selfIntersections) << f.name;
    EXPECT_EQ(0u, r.degenerate) << f.name;
    EXPECT_EQ(0u, r.verticesOffContours) << f.name;
    EXPECT_NEAR(0.0, volumeError, 0.15) << f.name;
    test::expectStepLogReplays(mesh.sewing);
  }
}

class PhantomSewing : public ::testing::TestWithParam<PhantomKind> {};

TEST_P(PhantomSewing, EveryFragmentIsClosedManifoldOutwardAndFreeOfIntersections) {
  expectEveryFragmentValid(GetParam());
}

// The final repair is what makes the mixed phantom's tibias valid: without it the proximal
// tibia keeps a pinched vertex where a 4-point island contour was fanned to one point, and the
// crossings its re-fill made; with it, the triangles around the defects are taken out and
// re-tiled, and the step log still replays the soup.
TEST(PhantomSewingRepair, TakesOutAndRetilesWhatTheHierarchyLeftCrossingOrPinched) {
  const Phantom phantom = noiselessPhantom(PhantomKind::Mixed);
  std::size_t defectsWithout = 0, repaired = 0;
  for (const PhantomFragment& f : phantom.fragments) {
    const PointCloud cloud = labelCloud(phantom.truth, static_cast<std::uint16_t>(f.label));
    MeshingOptions off;
    off.sewing.repairRounds = 0;
    const MeshReport before = validate(cloud, meshFragment(cloud, off).sewing.soup);
    defectsWithout += before.selfIntersections + before.nonManifoldVertices;
    const FragmentMesh mesh = meshFragment(cloud);
    const MeshReport after = validate(cloud, mesh.sewing.soup);
    EXPECT_EQ(0u, after.selfIntersections + after.nonManifoldVertices) << f.name;
    EXPECT_EQ(0u, mesh.sewing.counts.unrepaired) << f.name;
    EXPECT_TRUE(after.closed && after.manifold) << f.name;
    repaired += mesh.sewing.counts.repairedTriangles;
  }
  EXPECT_GT(defectsWithout, 0u) << "the case no longer needs the repair: pick a harder one";
  EXPECT_GT(repaired, 0u);
}

// The piece's work limit bounds the search over every strategy and repair round: cut to a
// fraction of what the mixed phantom's fragments need, the sewing stops early, says so and runs
// no second strategy; without a limit (0) it sews exactly as under the default one, which these
// fragments never reach.
TEST(PhantomSewingWork, StopsAtThePiecesWorkLimitAndSaysSo) {
  const Phantom phantom = noiselessPhantom(PhantomKind::Mixed);
  std::size_t cut = 0;
  for (const PhantomFragment& f : phantom.fragments) {
    const PointCloud cloud = labelCloud(phantom.truth, static_cast<std::uint16_t>(f.label));
    const FragmentMesh full = meshFragment(cloud);
    const SewingCounts& c = full.sewing.counts;
    EXPECT_FALSE(c.workLimitReached) << f.name;
    MeshingOptions unlimited;
    unlimited.sewing.workPerPoint = 0;
    EXPECT_EQ(full.sewing.soup.triangles, meshFragment(cloud, unlimited).sewing.soup.triangles)
        << f.name;
    // A limit of a tenth of the tests the full search made (a piece gets 1000 points' worth).
    MeshingOptions tight;
    tight.sewing.workPerPoint = static_cast<double>(c.crossingTests) / 10.0 /
                                static_cast<double>(std::max<std::size_t>(cloud.size(), 1000));
    if (tight.sewing.workPerPoint <= 0) continue;
    const FragmentMesh cutShort = meshFragment(cloud, tight);
    const SewingCounts& t = cutShort.sewing.counts;
    EXPECT_TRUE(t.workLimitReached) << f.name;
    // What the search left open, the fallback closed.
    EXPECT_TRUE(validate(cloud, cutShort.sewing.soup).closed) << f.name;
    EXPECT_EQ(1, t.strategiesRun) << f.name;
    EXPECT_LT(t.crossingTests, c.crossingTests) << f.name;
    ++cut;
  }
  EXPECT_GT(cut, 0u);
}

// The viewer's next option change need not wait for a sewing that takes a minute: the sewing
// checks the caller's flag at each job and fill (meshFragment checks it nowhere else, so a flag
// raised before the call is seen by the sewing's first job).
TEST(PhantomSewingWork, StopsWhenTheCallerCancels) {
  const Phantom phantom = noiselessPhantom(PhantomKind::Patella);
  const PointCloud cloud =
      labelCloud(phantom.truth, static_cast<std::uint16_t>(phantom.fragments[0].label));
  std::atomic<bool> cancel{true};
  EXPECT_THROW(meshFragment(cloud, {}, &cancel), Cancelled);
  cancel = false;
  EXPECT_NO_THROW(meshFragment(cloud, {}, &cancel));
}

INSTANTIATE_TEST_SUITE_P(Kinds, PhantomSewing,
                         ::testing::Values(PhantomKind::Patella, PhantomKind::Condyle,
                                           PhantomKind::Touching, PhantomKind::Mixed,
                                           PhantomKind::LongBone),
                         [](const auto& p) { return std::string(toString(p.param)); });

}  // namespace
}  // namespace fm
