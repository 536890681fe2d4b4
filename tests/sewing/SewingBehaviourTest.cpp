// What each sewing rule contributes, on stacks where the expected counts are known exactly.
#include "core/geometry/Error.h"
#include "core/mesh/Validate.h"
#include "core/sewing/ChainStrip.h"
#include "core/sewing/MeshFragment.h"
#include "core/sewing/SewFragment.h"
#include "tests/sewing/ContourStacks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace fm {
namespace {

/// Two octagons of radius 10 mm, slices 0 and 1 (ids 0..7 and 8..15).
PointCloud octagonPair() {
  std::vector<Vec2> lower, upper;
  for (int i = 0; i < 8; ++i) {
    lower.emplace_back(10 * std::cos(i * 0.785398), 10 * std::sin(i * 0.785398));
    upper.push_back(lower.back());
  }
  return test::makeStackCloud({{0, lower}, {1, upper}}, {1, 1, 1});
}

TEST(Sewing, PatchStripsCrossingInTheirSlicePairAreRetiledWithoutCrossing) {
  // Two patches of one slice pair whose strips cross: the first sews lower 0..4 to upper
  // 8..12, the second fans lower 4, 5 to upper 11, over the first strip's last triangles (what a
  // greedy fan does at an oblique wall). The sewing must not keep both.
  const PointCloud cloud = octagonPair();
  const std::vector<PointId> lowA{0, 1, 2, 3, 4}, upA{8, 9, 10, 11, 12};
  const std::vector<PointId> lowB{4, 5}, upB{11};
  const auto a = tileChains(cloud, lowA, upA, nullptr, 1000);
  const auto b = tileChains(cloud, lowB, upB, nullptr, 1000);
  ASSERT_TRUE(a && b);
  const std::vector<Vec3> positions = positionsOf(cloud);
  std::vector<Triangle> all = *a;
  all.insert(all.end(), b->begin(), b->end());
  ASSERT_GT(countSelfIntersections(positions, all), 0u) << "the case must really cross";

  const TetraTree tree = TetraTree::build(cloud);
  LeafPatches leaf;
  leaf.leaf = tree.leaves().front();
  leaf.patches.resize(2);
  leaf.patches[0].triangles = *a;
  leaf.patches[1].triangles = *b;
  const SewingResult result = sewFragment(cloud, tree, {leaf});
  EXPECT_GT(result.counts.prunedPatchTriangles, 0u);
  const MeshReport r = validate(cloud, result.soup);
  EXPECT_TRUE(r.closed) << r.boundaryEdges << " boundary edges";
  EXPECT_TRUE(r.manifold);
  EXPECT_EQ(0u, r.selfIntersections);
  EXPECT_EQ(0u, result.counts.crossingFills);
}

TEST(Sewing, PatchTrianglesReusingAHalfEdgeAreSetAsideNotRefusedOneByOne) {
  // A patch whose strip covers the lower 0..3 / upper 8..11 band twice (as a fan reusing a rung
  // would): every triangle using a half-edge twice is set aside before sewing, so the guard
  // refuses none and the band is sewn once.
  const PointCloud cloud = octagonPair();
  const std::vector<PointId> low{0, 1, 2, 3}, up{8, 9, 10, 11};
  const auto strip = tileChains(cloud, low, up, nullptr, 1000);
  ASSERT_TRUE(strip);
  const TetraTree tree = TetraTree::build(cloud);
  LeafPatches leaf;
  leaf.leaf = tree.leaves().front();
  leaf.patches.resize(1);
  leaf.patches[0].triangles = *strip;
  leaf.patches[0].triangles.push_back(strip->front());  // a half-edge used twice
  const SewingResult result = sewFragment(cloud, tree, {leaf});
  EXPECT_EQ(0u, result.counts.rejectedPatchTriangles);
  EXPECT_GT(result.counts.prunedPatchTriangles, 0u);
  EXPECT_TRUE(validate(cloud, result.soup).valid());
}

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

/// The marching-squares contours of slices 0..@p top of an @p nx x @p ny pixel mask, pixel
/// (i, j) of slice k inside when inside(k)(i, j), on 1 x 1 x 1.5 mm voxels.
template <typename Inside>
PointCloud maskStack(int nx, int ny, int top, const Inside& inside) {
  std::vector<test::MmLoop> loops;
  for (int k = 0; k <= top; ++k)
    for (const std::vector<Vec2>& c : test::marchingSquares(nx, ny, inside(k)))
      loops.push_back({k, c});
  return test::makeStackCloud(loops, {1, 1, 1.5});
}

/// @p cloud meshed: a valid mesh of one component with every contour point a vertex.
FragmentMesh meshedWhole(const PointCloud& cloud) {
  FragmentMesh mesh = meshFragment(cloud);
  const MeshReport r = validate(cloud, mesh.sewing.soup);
  EXPECT_TRUE(r.valid());
  EXPECT_EQ(1u, r.components);
  EXPECT_EQ(cloud.size(), r.vertices);
  return mesh;
}

TEST(Sewing, AFanOverALobeWithNothingAboveIsReplacedByTheLobeCappedFlat) {
  // A 30 x 30 mm block on slices 0..5; on slices 0..2 a U-shaped lobe juts out of its right side
  // (two arms round a notch open to the right). Above slice 2 the lobe ends: the true surface is
  // the arms' flat top. The seam from the lower arm's chain to a point of the block's edge on
  // slice 3 is a fan, some of whose triangles span the notch, over empty space on both slices;
  // the polish caps the arm flat on slice 2 instead.
  const auto inside = [](int k) {
    return [k](int i, int j) {
      if (i < 30 && j < 30) return true;
      if (k > 2 || i >= 45 || j < 5 || j >= 25) return false;
      return i < 33 || j < 11 || j >= 19;  // the base of the U, then its two arms
    };
  };
  const PointCloud cloud = maskStack(50, 32, 5, inside);
  const FragmentMesh mesh = meshedWhole(cloud);
  EXPECT_GE(mesh.sewing.counts.polishedFans, 1u);
  // Flat triangles on slice 2 over the lower arm (x 33..44.5, y 4.5..10.5 mm: 69 mm^2, less the
  // corner the ledge's chord cuts off: 51 mm^2 measured); a fan leaves none.
  double flatArea = 0;
  for (const Triangle& t : mesh.sewing.soup.triangles) {
    const Vec2 &a = cloud[t[0]].grid, &b = cloud[t[1]].grid, &c = cloud[t[2]].grid;
    const Vec2 centroid = (a + b + c) / 3.0;
    if (cloud[t[0]].slice == 2 && cloud[t[1]].slice == 2 && cloud[t[2]].slice == 2 &&
        centroid.x() > 33 && centroid.y() < 10.5)
      flatArea += 0.5 * std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
  }
  EXPECT_GT(flatArea, 0.5 * 69.0);
}

TEST(Sewing, ANotchWhoseOpeningMovesBetweenSlicesIsATunnelNotAFan) {
  // A 40 x 30 mm block on slices 0..5 with a notch (x 6..30, y 12..18 mm) that opens through a
  // channel to the block's bottom side on slices 0..2 and to its top side on slices 3..5 (001's
  // sacrum with --tolerance 0.43, slices 159-160). Slice 2's contour meets the notch before the
  // block's right side, slice 3's after it: the strip rule fans one across the other. The solid
  // is a block with a tunnel (Euler characteristic 0), and no triangle between slices 2 and 3
  // may stand in the notch or in the bone away from the walls.
  const auto inside = [](int k) {
    return [k](int i, int j) {
      if (i >= 6 && i < 30 && j >= 12 && j < 18) return false;             // the notch
      if (i >= 24 && i < 30 && (k <= 2 ? j < 12 : j >= 18)) return false;  // its channel
      return i >= 0 && i < 40 && j >= 0 && j < 30;
    };
  };
  const PointCloud cloud = maskStack(40, 30, 5, inside);
  const FragmentMesh mesh = meshedWhole(cloud);
  EXPECT_EQ(0, eulerCharacteristic(mesh.sewing.soup.triangles));
  // Whether every pixel within 1.5 voxels of @p c is bone (or every one empty) on both slices.
  const auto uniform = [&](const Vec2& c, bool bone) {
    for (int i = int(std::ceil(c.x() - 1.5)); i <= int(std::floor(c.x() + 1.5)); ++i)
      for (int j = int(std::ceil(c.y() - 1.5)); j <= int(std::floor(c.y() + 1.5)); ++j)
        if (inside(2)(i, j) != bone || inside(3)(i, j) != bone) return false;
    return true;
  };
  for (const Triangle& t : mesh.sewing.soup.triangles) {
    const auto &a = cloud[t[0]], &b = cloud[t[1]], &c = cloud[t[2]];
    if (std::min({a.slice, b.slice, c.slice}) != 2 || std::max({a.slice, b.slice, c.slice}) != 3)
      continue;
    const Vec2 centroid = (a.grid + b.grid + c.grid) / 3.0;
    EXPECT_FALSE(uniform(centroid, true) || uniform(centroid, false))
        << "a triangle away from every wall at " << centroid.transpose();
  }
}

/// The point of @p slice at grid position (x, y); a test failure when there is none.
PointId pointAt(const PointCloud& cloud, int slice, double x, double y) {
  for (PointId v = 0; v < cloud.size(); ++v)
    if (cloud[v].slice == slice && (cloud[v].grid - Vec2(x, y)).norm() < 1e-9) return v;
  ADD_FAILURE() << "no point at " << x << ", " << y << " on slice " << slice;
  return 0;
}

TEST(Sewing, APatchFanAcrossAThinBarIsSetAsideAndTheWallsAreSewn) {
  // A bar 30 x 8 mm on slices 0..3. The patch fans five points of its top side on slice 1 to one
  // point of its bottom side on slice 2 (what a strip's end fan does when a cone holds both
  // sides of a thin bar): a wall through the bone, 8 mm from any surface. The sewing must set
  // it aside and sew the bar's two sides as walls.
  const auto bar = [](int i, int j) { return i >= 5 && i < 35 && j >= 5 && j < 13; };
  std::vector<test::MmLoop> loops;
  for (int k = 0; k <= 3; ++k)
    for (const std::vector<Vec2>& c : test::marchingSquares(40, 18, bar)) loops.push_back({k, c});
  const PointCloud cloud = test::makeStackCloud(loops, {1, 1, 1});
  // Along the top side (y 12.5) the contour runs towards -x: consecutive ids, outward order.
  const PointId apex = pointAt(cloud, 2, 20, 4.5);
  LeafPatches leaf;
  const TetraTree tree = TetraTree::build(cloud);
  leaf.leaf = tree.leaves().front();
  leaf.patches.resize(1);
  for (int x = 22; x > 17; --x)
    leaf.patches[0].triangles.push_back(
        {pointAt(cloud, 1, x, 12.5), pointAt(cloud, 1, x - 1, 12.5), apex});

  const SewingResult result = sewFragment(cloud, tree, {leaf});
  const MeshReport r = validate(cloud, result.soup);
  EXPECT_TRUE(r.valid());
  EXPECT_EQ(1u, r.components);
  EXPECT_GE(result.counts.prunedPatchTriangles, 5u);
  EXPECT_EQ(0, result.counts.strategy);
  // No triangle between two slices stands inside the bar: every wall lies on its sides, so a
  // centroid is within a voxel of the bar's border (x 4.5..34.5, y 4.5..12.5).
  for (const Triangle& t : result.soup.triangles) {
    const auto &a = cloud[t[0]], &b = cloud[t[1]], &c = cloud[t[2]];
    if (a.slice == b.slice && b.slice == c.slice) continue;  // a cap
    const Vec2 centroid = (a.grid + b.grid + c.grid) / 3.0;
    EXPECT_FALSE(centroid.x() > 5.5 && centroid.x() < 33.5 && centroid.y() > 5.5 &&
                 centroid.y() < 11.5)
        << "a wall inside the bar at " << centroid.transpose() << ", slices " << a.slice << ", "
        << b.slice << ", " << c.slice;
  }
}

TEST(Sewing, AWideStripOverWhereOneSliceHasBoneIsKept) {
  // The bar moves 3 mm in y between slices 1 and 2: a patch strip from its top side on slice 1
  // (y 12.5) to its top side on slice 2 (y 15.5) has rungs 3 voxels long, but it stands where
  // only slice 2 has bone, as a wall between two offset contours does. It must stay.
  const auto bar = [](int shift) {
    return [shift](int i, int j) { return i >= 5 && i < 35 && j >= 5 + shift && j < 13 + shift; };
  };
  std::vector<test::MmLoop> loops;
  for (int k = 0; k <= 3; ++k)
    for (const std::vector<Vec2>& c : test::marchingSquares(40, 20, bar(k < 2 ? 0 : 3)))
      loops.push_back({k, c});
  const PointCloud cloud = test::makeStackCloud(loops, {1, 1, 1});
  LeafPatches leaf;
  const TetraTree tree = TetraTree::build(cloud);
  leaf.leaf = tree.leaves().front();
  leaf.patches.resize(1);
  for (int x = 22; x > 17; --x) {  // both top sides run towards -x (counter-clockwise)
    const PointId a = pointAt(cloud, 1, x, 12.5), aNext = pointAt(cloud, 1, x - 1, 12.5);
    const PointId b = pointAt(cloud, 2, x, 15.5), bNext = pointAt(cloud, 2, x - 1, 15.5);
    leaf.patches[0].triangles.push_back({a, aNext, b});
    leaf.patches[0].triangles.push_back({bNext, b, aNext});
  }
  const SewingResult result = sewFragment(cloud, tree, {leaf});
  EXPECT_EQ(0u, result.counts.prunedPatchTriangles);
  EXPECT_EQ(0, result.counts.strategy);
  const MeshReport r = validate(cloud, result.soup);
  EXPECT_TRUE(r.valid());
  EXPECT_EQ(1u, r.components);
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
