#include "core/pipeline/Pipeline.h"

#include "core/compare/MarchingCubes.h"
#include "core/imaging/GridConversion.h"
#include "core/mesh/Distance.h"
#include "core/mesh/Export.h"
#include "core/mesh/SelfIntersection.h"
#include "core/mesh/Validate.h"
#include "core/patches/IsolatedRuns.h"
#include "core/phantom/Phantom.h"
#include "core/pipeline/StudySource.h"
#include "core/sewing/SewFragment.h"
#include "core/tetratree/EuclideanClusters.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <utility>
#include <vector>

namespace fm {
namespace {

Study patellaStudy() {
  PhantomOptions o;
  o.size = {80, 80, 40};
  o.spacingMm = Vec3(0.8, 0.8, 1.5);
  Study s;
  s.ct = toItkImage(makePhantom(o).ct);
  s.source = "phantom:patella";
  return s;
}

std::size_t runsOf(const Pipeline& p, Stage s) {
  return p.pieces().front()->runs()[index(s)];
}

TEST(Pipeline, PatellaGivesOneValidClosedMesh) {
  Pipeline p;
  p.setStudy(patellaStudy());
  p.run();
  ASSERT_EQ(p.pieces().size(), 1u);
  const FragmentMesher& m = *p.pieces().front();
  const MeshReport& r = m.report();
  EXPECT_TRUE(r.closed);
  EXPECT_TRUE(r.manifold);
  EXPECT_TRUE(r.outward);
  EXPECT_EQ(r.selfIntersections, 0u);
  EXPECT_EQ(r.components, 1u);
  EXPECT_EQ(r.verticesOffContours, 0u);
  EXPECT_EQ(r.vertices, m.cloud().size()) << "every contour point is a mesh vertex";
  EXPECT_TRUE(r.valid());
}

TEST(Pipeline, ThePatellaStaysValidInTheFloatsBinaryStlStores) {
  // The CLI's default phantom (0.7 mm pixels: not a binary fraction of a millimetre). Binary STL
  // stores float coordinates; a flat triangle over three points of a straight contour run is
  // nearly collinear in double and came out exactly collinear or flipped in float, and the
  // independent CGAL check counted 12 crossing pairs on the exported file. With the positions
  // rounded as the STL writer rounds them, no triangle is degenerate and none cross.
  Study study;
  study.ct = toItkImage(makePhantom(PhantomOptions{}).ct);
  Pipeline p;
  p.setStudy(study);
  p.run();
  ASSERT_EQ(p.pieces().size(), 1u);
  const FragmentMesher& m = *p.pieces().front();
  ASSERT_TRUE(m.report().valid());
  std::vector<Vec3> rounded;
  for (const Vec3& q : positionsOf(m.cloud()))
    rounded.emplace_back(static_cast<float>(q.x()), static_cast<float>(q.y()),
                         static_cast<float>(q.z()));
  EXPECT_EQ(0u, countDegenerateTriangles(rounded, m.sewing().soup.triangles));
  EXPECT_EQ(0u, selfIntersectingPairs(rounded, m.sewing().soup.triangles).size());
}

TEST(Pipeline, AChangedOptionRerunsOnlyTheStagesAfterIt) {
  Pipeline p;
  p.setStudy(patellaStudy());
  p.run();
  const std::uint64_t treeRevision = p.pieces().front()->tree().revision();
  for (Stage s : {Stage::Tree, Stage::Clusters, Stage::Patches, Stage::Sewing, Stage::Validation})
    EXPECT_EQ(runsOf(p, s), 1u) << toString(s);

  PipelineOptions o = p.options();
  o.sewing.maxGapMm = 5.0;
  p.setOptions(o);
  p.run();
  EXPECT_EQ(p.runs(Stage::Segmentation), 1u);
  EXPECT_EQ(p.runs(Stage::Contours), 1u);
  EXPECT_EQ(runsOf(p, Stage::Tree), 1u);
  EXPECT_EQ(runsOf(p, Stage::Clusters), 1u);
  EXPECT_EQ(runsOf(p, Stage::Patches), 1u);
  EXPECT_EQ(runsOf(p, Stage::Sewing), 2u);
  EXPECT_EQ(runsOf(p, Stage::Validation), 2u);
  EXPECT_EQ(p.pieces().front()->tree().revision(), treeRevision) << "the tree was not touched";

  o.clusterDistanceMm = 3.0;
  p.setOptions(o);
  p.run();
  EXPECT_EQ(runsOf(p, Stage::Tree), 1u);
  EXPECT_EQ(runsOf(p, Stage::Clusters), 2u);
  EXPECT_EQ(runsOf(p, Stage::Patches), 2u);
  EXPECT_EQ(runsOf(p, Stage::Sewing), 3u);

  // The tree stays live: a new depth updates it in place (a new revision), it is not re-made.
  o.tree.maxLeafPoints = 400;
  p.setOptions(o);
  p.run();
  EXPECT_EQ(runsOf(p, Stage::Tree), 2u);
  EXPECT_GT(p.pieces().front()->tree().revision(), treeRevision);
  EXPECT_EQ(p.runs(Stage::Contours), 1u);

  // Nothing changed: nothing runs.
  p.run();
  EXPECT_EQ(runsOf(p, Stage::Tree), 2u);
  EXPECT_EQ(runsOf(p, Stage::Validation), 4u);

  // The threshold is upstream of everything: the pieces are made anew.
  o.segmentation.thresholdHu = 300;
  p.setOptions(o);
  p.run();
  EXPECT_EQ(p.runs(Stage::Segmentation), 2u);
  EXPECT_EQ(p.runs(Stage::Contours), 2u);
  EXPECT_EQ(runsOf(p, Stage::Tree), 1u) << "a fresh mesher per piece";
}

// A re-run keeps the crossing pairs of the last soup validated (CrossingMemo.h), for the
// repair's search and the validation's: the soup and the report are what a fresh sewing and a
// fresh validation give.
TEST(Pipeline, ARerunTakingCrossingsFromTheLastSoupGivesWhatAFreshOneGives) {
  Pipeline p;
  p.setStudy(patellaStudy());
  p.run();
  for (int leafPoints : {60, 30}) {
    const std::vector<Triangle> was = p.pieces().front()->sewing().soup.triangles;
    PipelineOptions o = p.options();
    o.tree.maxLeafPoints = leafPoints;
    o.clusterDistanceMm = leafPoints / 20.0;
    p.setOptions(o);
    p.run();
    const FragmentMesher& m = *p.pieces().front();
    // The soup changed (the sewing's search took what it kept from the last soup's memo), and
    // the validation took every triangle from the memo the sewing searched (nothing was
    // repaired or polished on the patella).
    ASSERT_NE(was, m.sewing().soup.triangles) << "leaf points " << leafPoints;
    EXPECT_EQ(m.crossings().lastHeld(), m.sewing().soup.size());
    const SewingResult fresh = sewFragment(m.cloud(), m.tree(), m.patches(), o.sewing);
    EXPECT_EQ(fresh.soup.triangles, m.sewing().soup.triangles) << "leaf points " << leafPoints;
    EXPECT_EQ(fresh.counts.crossingTests, m.sewing().counts.crossingTests);
    const MeshReport r = validate(m.cloud(), m.sewing().soup, o.validation);
    EXPECT_EQ(r.selfIntersections, m.report().selfIntersections);
    EXPECT_EQ(r.valid(), m.report().valid());
  }
}

// The patches as the sewing takes them in (SewingPreparation) depend on no sewing option: a
// re-sew takes them from the last sewing, a re-patch prepares them anew, and either gives what a
// fresh sewing gives. On the condyle phantom a narrower threshold moves seams up the tree.
TEST(Pipeline, AReSewStartsFromThePatchesTheLastSewingPrepared) {
  Pipeline p;
  p.setStudy(openStudy("phantom:condyle", {}).study);
  p.run();
  EXPECT_EQ(p.pieces().front()->sewingPreparation().made(), 1u);
  EXPECT_EQ(p.pieces().front()->sewingPreparation().size(), 1u) << "the first strategy's only";
  auto expectFresh = [&](const std::string& what) {
    const FragmentMesher& m = *p.pieces().front();
    const SewingResult fresh = sewFragment(m.cloud(), m.tree(), m.patches(), p.options().sewing);
    EXPECT_EQ(fresh.soup.triangles, m.sewing().soup.triangles) << what;
    EXPECT_EQ(fresh.soup.step, m.sewing().soup.step) << what;
    EXPECT_EQ(fresh.steps.size(), m.sewing().steps.size()) << what;
    EXPECT_EQ(fresh.patchLeaf, m.sewing().patchLeaf) << what;
    EXPECT_EQ(fresh.counts.prunedPatchTriangles, m.sewing().counts.prunedPatchTriangles) << what;
    EXPECT_EQ(fresh.counts.deferredGaps, m.sewing().counts.deferredGaps) << what;
    EXPECT_EQ(fresh.counts.crossingTests, m.sewing().counts.crossingTests) << what;
  };
  const std::size_t firstDeferred = p.pieces().front()->sewing().counts.deferredGaps;
  PipelineOptions o = p.options();
  bool changed = false;
  for (double gapMm : {0.5, 1.0}) {
    o.sewing.maxGapMm = gapMm;
    p.setOptions(o);
    p.run();
    EXPECT_EQ(p.pieces().front()->sewingPreparation().made(), 1u) << "gap " << gapMm;
    expectFresh("re-sew, gap " + std::to_string(gapMm));
    changed |= p.pieces().front()->sewing().counts.deferredGaps != firstDeferred;
  }
  EXPECT_TRUE(changed) << "a sewing threshold that moves a seam up the tree";

  o.clusterDistanceMm = 3.0;
  p.setOptions(o);
  p.run();
  EXPECT_EQ(p.pieces().front()->sewingPreparation().made(), 2u) << "new patches, prepared anew";
  expectFresh("re-patch");
}

// A leaf whose points did not change keeps its clusters, and a cluster whose points did not
// change keeps its patch: what the stages give is what they give from scratch on the same tree.
TEST(Pipeline, ARerunKeepsTheClustersAndPatchesOfWhatDidNotChange) {
  Pipeline p;
  p.setStudy(openStudy("phantom:condyle", {}).study);
  p.run();
  auto expectFromScratch = [&](const std::string& what) {
    const FragmentMesher& m = *p.pieces().front();
    std::vector<std::vector<PointId>> clusters;
    for (NodeId leaf : m.tree().leaves())
      for (auto& c : euclideanClusters(m.cloud(), m.tree().points(leaf), m.clusterDistanceMm()))
        clusters.push_back(std::move(c));
    absorbIsolatedRuns(m.cloud(), clusters, p.options().patches.isolatedRunMaxPoints);
    EXPECT_EQ(clusters, m.clusters()) << what;
    std::size_t c = 0, patches = 0;
    PatchStats summed;
    for (const LeafPatches& lp : m.patches())
      for (const Patch& patch : lp.patches) {
        while (c < clusters.size() && clusters[c].empty()) ++c;
        ASSERT_LT(c, clusters.size()) << what;
        PatchStats stats;
        const Patch scratch = buildPatch(m.cloud(), clusters[c++], p.options().patches, &stats);
        summed.add(stats);
        EXPECT_EQ(scratch.triangles, patch.triangles) << what << ", patch " << patches;
        EXPECT_EQ(scratch.unsewn.size(), patch.unsewn.size()) << what << ", patch " << patches;
        EXPECT_EQ(scratch.branchEnds.size(), patch.branchEnds.size()) << what;
        EXPECT_EQ(scratch.isolatedRuns, patch.isolatedRuns) << what << ", patch " << patches++;
      }
    EXPECT_EQ(summed.summary(), m.patchStats().summary()) << what;
    const SewingResult fresh = sewFragment(m.cloud(), m.tree(), m.patches(), p.options().sewing);
    EXPECT_EQ(fresh.soup.triangles, m.sewing().soup.triangles) << what;
  };
  EXPECT_EQ(p.pieces().front()->reusedLeaves(), 0u);
  EXPECT_EQ(p.pieces().front()->reusedPatches(), 0u);

  PipelineOptions o = p.options();
  o.tree.maxLeafPoints = 1800;  // some leaves of 1 500 to 1 800 points are no longer split
  p.setOptions(o);
  p.run();
  const std::size_t leaves = p.pieces().front()->tree().leaves().size();
  EXPECT_GT(p.pieces().front()->reusedLeaves(), 0u);
  EXPECT_LT(p.pieces().front()->reusedLeaves(), leaves) << "a leaf that changed";
  EXPECT_GT(p.pieces().front()->reusedPatches(), 0u);
  expectFromScratch("leaf size");

  o.clusterDistanceMm = 2.0;  // every leaf clustered again; the clusters that stay keep patches
  p.setOptions(o);
  p.run();
  EXPECT_EQ(p.pieces().front()->reusedLeaves(), 0u);
  EXPECT_GT(p.pieces().front()->reusedPatches(), 0u);
  expectFromScratch("cluster distance");

  // Nothing changed, the clusters made again twice: every leaf and every patch is taken.
  auto patchCount = [&] {
    std::size_t n = 0;
    for (const LeafPatches& lp : p.pieces().front()->patches()) n += lp.patches.size();
    return n;
  };
  for (int again = 0; again < 2; ++again) {
    p.pieces().front()->invalidateFrom(Stage::Clusters);
    p.run();
    EXPECT_EQ(p.pieces().front()->reusedLeaves(), p.pieces().front()->tree().leaves().size());
    EXPECT_EQ(p.pieces().front()->reusedPatches(), patchCount());
    expectFromScratch("again " + std::to_string(again));
  }

  // The isolated runs' length moves points between the clusters after they are found: every
  // leaf keeps its clusters, every patch is built again (a patch option changed).
  o.patches.isolatedRunMaxPoints = 0;
  p.setOptions(o);
  p.run();
  EXPECT_EQ(p.pieces().front()->reusedLeaves(), p.pieces().front()->tree().leaves().size());
  EXPECT_EQ(p.pieces().front()->reusedPatches(), 0u);
  expectFromScratch("isolated runs");

  o.patches.finishFactor = 2.5;  // every patch built again
  p.setOptions(o);
  p.run();
  EXPECT_EQ(p.pieces().front()->reusedPatches(), 0u);
  expectFromScratch("finish factor");
}

TEST(Pipeline, APreparationOfOtherPatchesIsNotTaken) {
  Pipeline p;
  p.setStudy(patellaStudy());
  p.run();
  const FragmentMesher& m = *p.pieces().front();
  SewingPreparation prepared;
  sewFragment(m.cloud(), m.tree(), m.patches(), p.options().sewing, nullptr, true, nullptr,
              &prepared);
  EXPECT_EQ(prepared.made(), 1u);
  // The same patches less one: a sewing handed the preparation of the others makes its own.
  std::vector<LeafPatches> fewer = m.patches();
  ASSERT_FALSE(fewer.front().patches.empty());
  fewer.front().patches.pop_back();
  const SewingResult taken = sewFragment(m.cloud(), m.tree(), fewer, p.options().sewing, nullptr,
                                         true, nullptr, &prepared);
  EXPECT_EQ(prepared.made(), 2u);
  const SewingResult fresh = sewFragment(m.cloud(), m.tree(), fewer, p.options().sewing);
  EXPECT_EQ(taken.soup.triangles, fresh.soup.triangles);
  EXPECT_EQ(taken.patchLeaf, fresh.patchLeaf);
  EXPECT_NE(taken.soup.triangles, m.sewing().soup.triangles);
  prepared.clear();
  EXPECT_EQ(prepared.size(), 0u);
}

TEST(Pipeline, GivenLabelsSkipSegmentation) {
  PhantomOptions o;
  o.size = {80, 80, 40};
  const Phantom phantom = makePhantom(o);
  Pipeline p;
  Study s;
  s.ct = toItkImage(phantom.ct);
  p.setStudy(s, toItkImage(phantom.truth));
  p.run();
  EXPECT_EQ(p.runs(Stage::Segmentation), 0u);
  EXPECT_EQ(p.pieces().size(), 1u);
}

TEST(Pipeline, CancelStopsAndALaterRunFinishes) {
  Pipeline p;
  p.setStudy(patellaStudy());
  std::atomic<bool> cancel{true};
  p.run({}, nullptr);  // segment and mesh once
  PipelineOptions o = p.options();
  o.sewing.maxGapMm = 4.0;
  p.setOptions(o);
  EXPECT_THROW(p.run({}, &cancel), Cancelled);
  cancel = false;
  p.run({}, &cancel);
  EXPECT_TRUE(p.pieces().front()->report().valid());
  EXPECT_EQ(runsOf(p, Stage::Sewing), 2u);
}

TEST(Pipeline, OneSliceFragmentsAreReportedNotMeshed) {
  HuGrid ct;
  ct.size = {20, 20, 6};
  ct.voxels.assign(ct.count(), -1000.0f);
  for (int k = 1; k < 5; ++k)
    for (int j = 3; j < 12; ++j)
      for (int i = 3; i < 12; ++i) ct.at(i, j, k) = 1200.0f;
  for (int j = 14; j < 18; ++j)
    for (int i = 14; i < 18; ++i) ct.at(i, j, 2) = 1200.0f;  // a one-slice plate
  Study s;
  s.ct = toItkImage(ct);
  Pipeline p;
  PipelineOptions o;
  o.segmentation.minFragmentMm3 = 1;
  p.setOptions(o);
  p.setStudy(s);
  p.run();
  ASSERT_EQ(p.pieces().size(), 1u);
  ASSERT_EQ(p.problems().size(), 1u);
  EXPECT_NE(p.problems()[0].message.find("single slice"), std::string::npos)
      << p.problems()[0].message;
  EXPECT_TRUE(p.pieces().front()->report().valid());
}

TEST(Pipeline, SewingTheNextStrategyAheadGivesWhatSewingInTurnGives) {
  // The long-bone phantom's shaft is not valid with the first run of the first strategy, so its
  // second run has the next strategy's first run sewn ahead, then abandoned (the second run is
  // valid); the two take their preparations from the pipeline's SewingPreparation, from two
  // threads. Sewn one run at a time instead, with no preparation kept, every piece has the same
  // soup, steps and counts.
  Pipeline p;
  p.setStudy(openStudy("phantom:longbone", {}).study);
  p.run();
  ASSERT_FALSE(p.pieces().empty());
  int severalRuns = 0;
  for (const auto& m : p.pieces()) {
    const SewingResult inTurn =
        sewFragment(m->cloud(), m->tree(), m->patches(), p.options().sewing, nullptr, false);
    EXPECT_EQ(inTurn.soup.triangles, m->sewing().soup.triangles);
    EXPECT_EQ(inTurn.soup.step, m->sewing().soup.step);
    EXPECT_EQ(inTurn.steps.size(), m->sewing().steps.size());
    EXPECT_EQ(inTurn.counts.strategy, m->sewing().counts.strategy);
    EXPECT_EQ(inTurn.counts.seamFallback, m->sewing().counts.seamFallback);
    EXPECT_EQ(inTurn.counts.strategiesRun, m->sewing().counts.strategiesRun);
    EXPECT_EQ(inTurn.counts.crossingTests, m->sewing().counts.crossingTests);
    severalRuns += m->sewing().counts.strategiesRun > 1;
  }
  EXPECT_GT(severalRuns, 0) << "a piece that sews a strategy ahead";
}

/// A box of voxels [i0, i1) x [j0, j1) x [k0, k1).
struct Box {
  int i0, i1, j0, j1, k0, k1;
};

/// The pipeline run on @p labels (1 mm grid) as given, with a CT of bone where they are.
void runOnLabels(Pipeline& p, const LabelGrid& labels) {
  HuGrid ct;
  ct.size = labels.size;
  for (std::uint16_t l : labels.voxels) ct.voxels.push_back(l ? 1200.0f : -1000.0f);
  Study s;
  s.ct = toItkImage(ct);
  p.setStudy(s, toItkImage(labels));
  p.run();
}

/// The pipeline run on label 1 over each box of a 1 mm grid.
void runOnBoxes(Pipeline& p, const std::array<int, 3>& size, const std::vector<Box>& boxes) {
  LabelGrid labels;
  labels.size = size;
  labels.voxels.assign(labels.count(), 0);
  for (const Box& b : boxes)
    for (int k = b.k0; k < b.k1; ++k)
      for (int j = b.j0; j < b.j1; ++j)
        for (int i = b.i0; i < b.i1; ++i) labels.at(i, j, k) = 1;
  runOnLabels(p, labels);
}

TEST(Pipeline, ASaddleUnderABarIsClosedUnderTheBar) {
  // Two blocks, joined on the upper slices by an L-shaped bar that goes round an empty corner.
  // At the slice pair where the bar begins, one contour above (blocks and bar) meets two below:
  // a saddle. Every chord between the two lower contours cuts across the empty corner: bridged
  // there, the mesh stood 8.56 mm from marching cubes on this 1 mm grid. Bridged across the bar
  // (a chord of the upper contour, inside it and over empty space), the bar's underside is
  // capped flat and the mesh stays within a voxel diagonal of marching cubes (0.5 mm measured).
  Pipeline p;
  runOnBoxes(p, {40, 40, 8},
             {{5, 12, 5, 12, 1, 7},     // block A
              {24, 34, 26, 34, 1, 7},   // block B
              {12, 30, 8, 10, 4, 7},    // the bar, along A's side...
              {28, 30, 8, 28, 4, 7}});  // ...and down to B
  ASSERT_EQ(p.pieces().size(), 1u);
  const FragmentMesher& m = *p.pieces().front();
  ASSERT_TRUE(m.report().valid());
  EXPECT_EQ(m.report().vertices, m.cloud().size());
  EXPECT_EQ(m.sewing().counts.strategy, 0) << "with the first strategy";
  const McSurface mc = marchingCubesOfOuterContours(p.mask(0), m.cloud().frame);
  const std::vector<Vec3> ours = positionsOf(m.cloud());
  const DistanceReport d =
      surfaceDistance({ours, m.sewing().soup.triangles}, {mc.positions, mc.triangles});
  EXPECT_LE(d.hausdorffMm, std::sqrt(3.0)) << "one voxel diagonal";
}

TEST(Pipeline, MarchingCubesComparisonCountsTheOuterSolidsVoxels) {
  // A block 10 x 8 x 6 voxels (1 mm) with a closed cavity 4 x 4 x 3: the outer solid, each
  // slice's holes filled, is the whole block.
  LabelGrid labels;
  labels.size = {16, 14, 9};
  labels.voxels.assign(labels.count(), 0);
  for (int k = 1; k < 7; ++k)
    for (int j = 2; j < 10; ++j)
      for (int i = 2; i < 12; ++i)
        labels.at(i, j, k) = (k >= 3 && k < 6 && i >= 5 && i < 9 && j >= 4 && j < 8) ? 0 : 1;
  Pipeline p;
  runOnLabels(p, labels);
  ASSERT_EQ(p.pieces().size(), 1u);
  const FragmentMesher& m = *p.pieces().front();
  ASSERT_TRUE(m.report().valid());
  const std::vector<Vec3> ours = positionsOf(m.cloud());
  const McComparison c =
      compareWithMarchingCubes(p.mask(0), m.cloud().frame, {ours, m.sewing().soup.triangles});
  EXPECT_DOUBLE_EQ(480.0, c.outer.voxelVolumeMm3);
  EXPECT_LT(c.outer.volumeMm3, c.outer.voxelVolumeMm3);
  EXPECT_LT(c.volumeMm3, c.outer.volumeMm3) << "the raw mask's cavity";
  // The cavity's surface is the raw comparison's farthest part from ours, which has none there.
  const Vec3 centre = m.cloud().frame.toPhysical(6.5, 5.5, 4.0);
  ASSERT_TRUE(c.distance && c.outer.distance);
  EXPECT_EQ(c.distance->hausdorffMm, c.distance->maxBToAMm);
  EXPECT_LT((c.distance->farthestOnB - centre).norm(), 3.0);
}

TEST(Pipeline, ContoursThatCrossWithNoCornerInsideTheOtherAreSewn) {
  // A bar along i on slice 1 and a bar along j on slice 2, one voxel wide, crossing at one
  // voxel (the piece's only face between the slices). Simplified, each bar keeps only its end
  // points: no corner of one lies inside the other, yet their regions overlap where the edges
  // cross. Taken for contours that face nothing, both were capped on both sides as flat
  // slivers, and the piece had no triangle (abdomen-ct at half its spacing has such pieces).
  Pipeline p;
  PipelineOptions o = p.options();
  o.contours.simplifyToleranceMm = 0.25;
  p.setOptions(o);
  runOnBoxes(p, {12, 12, 5}, {{2, 9, 5, 6, 1, 2}, {5, 6, 2, 9, 2, 3}});
  ASSERT_EQ(p.pieces().size(), 1u);
  const FragmentMesher& m = *p.pieces().front();
  EXPECT_EQ(m.cloud().size(), 12u) << "six points a bar";
  EXPECT_EQ(m.sewing().counts.flatContours, 0u);
  EXPECT_TRUE(m.report().valid());
  EXPECT_EQ(m.report().vertices, m.cloud().size());
  EXPECT_EQ(m.emptyMeshReason(0.25), "");
}

/// A piece of two contours (grid coordinates, counter-clockwise) on slices 1 and 2, meshed.
FragmentMesher meshTwoContours(std::vector<Vec2> lower, std::vector<Vec2> upper) {
  LabelGrid labels;
  labels.size = {4, 4, 4};
  labels.voxels.assign(labels.count(), 0);
  labels.at(1, 1, 1) = 1;
  ContourOptions all;
  all.minPieceVoxels = 1;
  FragmentContours f;
  f.frame = extractContours(*toItkImage(labels), all).at(0).frame;
  const auto contour = [&](int slice, std::vector<Vec2> grid) {
    Contour c;
    c.slice = slice;
    for (const Vec2& g : grid) c.points.push_back(f.frame.toPhysical(g.x(), g.y(), slice));
    c.grid = std::move(grid);
    return c;
  };
  f.contours = {contour(1, std::move(lower)), contour(2, std::move(upper))};
  f.voxels = 2;
  FragmentMesher m(std::move(f));
  m.update(PipelineOptions{});
  return m;
}

TEST(Pipeline, ContoursThatShareCornersAndOverlapAreSewn) {
  // From abdomen-ct label 15 with --tolerance 1.5, in grid units: a 4-point trapezoid on one
  // slice and a 4-point diamond on the next, two corners shared and a third of the diamond on
  // the trapezoid's edge. Their regions overlap (half the diamond), yet no corner of either lies
  // strictly inside the other and no two edges cross: both were capped on either side as flat
  // slivers.
  const FragmentMesher m = meshTwoContours({{11, 64.5}, {10.5, 64}, {10.5, 63}, {11, 62.5}},
                                           {{11, 64.5}, {10.5, 64}, {11, 63.5}, {11.5, 64}});
  EXPECT_EQ(m.sewing().counts.flatContours, 0u);
  EXPECT_TRUE(m.report().valid());
  EXPECT_EQ(m.report().components, 1u);
  EXPECT_EQ(m.report().vertices, 8u);
}

TEST(Pipeline, ContoursThatOnlyTouchAlongAnEdgeDoNotFaceEachOther) {
  // Two triangles on either side of the line y = x + 53.5, sharing only the segment
  // (0.5, 54)-(1, 54.5), which lies inside an edge of the first (a contour simplified apart
  // from its neighbour keeps different points of one line). Cut at 1/5 and 2/5 of that edge,
  // the piece between computed as p + t d lands a rounding error inside the second triangle;
  // taken as the mean of its two corners it lies on the edge.
  const FragmentMesher m =
      meshTwoContours({{0, 53.5}, {2.5, 56}, {0.5, 55}}, {{1, 51.5}, {1, 54.5}, {0.5, 54}});
  EXPECT_EQ(m.sewing().counts.flatContours, 2u) << "each faces nothing";
  EXPECT_EQ(m.report().triangles, 0u);
}

TEST(Pipeline, APieceTheSewingLeavesEmptyIsNamedNotMeasuredNorExported) {
  // Two squares on neighbouring slices whose regions do not overlap (not one piece of a label
  // map, whose pieces join slices through faces; given to the mesher as one piece): each contour
  // faces nothing, is a flat sliver, and no triangle is left.
  LabelGrid labels;
  labels.size = {12, 12, 4};
  labels.voxels.assign(labels.count(), 0);
  for (int j = 2; j < 4; ++j)
    for (int i = 2; i < 4; ++i) labels.at(i, j, 1) = labels.at(i + 5, j + 5, 2) = 1;
  const LabelImage::Pointer image = toItkImage(labels);
  FragmentContours f;
  ContourOptions all;
  all.minPieceVoxels = 1;
  for (const FragmentContours& c : extractContours(*image, all)) {
    f.frame = c.frame;
    f.contours.insert(f.contours.end(), c.contours.begin(), c.contours.end());
    f.voxels += c.voxels;
  }
  ASSERT_EQ(f.contours.size(), 2u);
  FragmentMesher m(std::move(f));
  m.update(PipelineOptions{});
  EXPECT_EQ(m.report().triangles, 0u);
  EXPECT_FALSE(m.report().valid());
  const std::string why = m.emptyMeshReason(0.0);
  EXPECT_NE(why.find("no triangle"), std::string::npos) << why;
  EXPECT_NE(why.find("flat sliver"), std::string::npos) << why;
  EXPECT_NE(why.find("slices 1-2"), std::string::npos) << why;
  EXPECT_EQ(why.find("tolerance"), std::string::npos) << why;
  EXPECT_NE(m.emptyMeshReason(1.5).find("tolerance of 1.5 mm"), std::string::npos);
  // Nor is an empty file written.
  const auto target = std::filesystem::path(FRAGMESH_TEST_BINARY_DIR) / "empty-piece.stl";
  std::filesystem::remove(target);
  EXPECT_THROW(exportMesh(m.cloud(), m.sewing().soup, target), InputError);
  EXPECT_FALSE(std::filesystem::exists(target));
}

TEST(Pipeline, MarchingCubesMakesUpNoDistanceToAnEmptySurface) {
  Pipeline p;
  runOnBoxes(p, {10, 10, 6}, {{2, 6, 2, 6, 1, 4}});
  ASSERT_EQ(p.pieces().size(), 1u);
  const McComparison c = compareWithMarchingCubes(p.mask(0), p.pieces().front()->cloud().frame,
                                                  {std::span<const Vec3>{}, {}});
  EXPECT_GT(c.triangles, 0u);
  EXPECT_GT(c.volumeMm3, 0.0);
  EXPECT_FALSE(c.distance);
  EXPECT_FALSE(c.outer.distance);
}

TEST(Pipeline, AMeshedPieceHasNoEmptyMeshReason) {
  Pipeline p;
  runOnBoxes(p, {10, 10, 6}, {{2, 6, 2, 6, 1, 4}});
  ASSERT_EQ(p.pieces().size(), 1u);
  ASSERT_TRUE(p.pieces().front()->report().valid());
  EXPECT_EQ(p.pieces().front()->emptyMeshReason(0.5), "");
}

/// Our volume and marching cubes' (on the slice-filled mask) for label 1 over @p boxes, each
/// box's slices [1, 1 + slices).
std::pair<double, double> volumesOfPrism(const std::vector<Box>& section, int slices) {
  std::vector<Box> boxes = section;
  for (Box& b : boxes) b.k0 = 1, b.k1 = 1 + slices;
  Pipeline p;
  runOnBoxes(p, {12, 12, slices + 2}, boxes);
  EXPECT_EQ(p.pieces().size(), 1u);
  if (p.pieces().size() != 1) return {0, 0};
  const FragmentMesher& m = *p.pieces().front();
  EXPECT_TRUE(m.report().valid());
  const McSurface mc = marchingCubesOfOuterContours(p.mask(0), m.cloud().frame);
  return {m.report().volumeMm3, signedVolume(mc.positions, mc.triangles)};
}

TEST(Pipeline, ADiagonalJoinInASliceHoldsHalfAVoxelMoreThanMarchingCubes) {
  // Two squares of 2 x 2 voxels meeting at one corner, stacked into a prism. Our contours join
  // diagonal neighbours (8-connected, as the pieces are), so each slice's contour bridges the
  // corner and bounds half a voxel more than the two squares apart; marching cubes keeps them
  // apart there. Lengthening the prism by some slices adds to each volume its section's area
  // times their thickness, so the difference of the two additions is that half voxel per slice.
  // Thin pieces with many diagonal joins are over marching cubes by this much (docs/method.md).
  const std::vector<Box> corner = {{2, 4, 2, 4, 0, 0}, {4, 6, 4, 6, 0, 0}};
  const auto [ours4, mc4] = volumesOfPrism(corner, 4);
  const auto [ours10, mc10] = volumesOfPrism(corner, 10);
  EXPECT_NEAR(7.5 * 6, ours10 - ours4, 1e-9) << "two squares of 3.5 mm2 and the bridge's 0.5";
  EXPECT_NEAR(7.0 * 6, mc10 - mc4, 1e-9) << "the two squares apart";
  // One square alone: the same section for both.
  const std::vector<Box> square = {{2, 4, 2, 4, 0, 0}};
  const auto [oursSquare4, mcSquare4] = volumesOfPrism(square, 4);
  const auto [oursSquare10, mcSquare10] = volumesOfPrism(square, 10);
  EXPECT_NEAR(oursSquare10 - oursSquare4, mcSquare10 - mcSquare4, 1e-9);
}

TEST(Pipeline, ASpurTouchingTheBodyOnTheNextSliceIsOneComponent) {
  // A spur beside a block starts one slice lower than the block's tongue that reaches it: its
  // first contour overlaps its own contour above and, by one voxel, the block's. Paired with its
  // own alone (a plain ring), the spur was sewn as a second shell; it is a branch.
  Pipeline p;
  runOnBoxes(p, {24, 20, 9},
             {{2, 11, 2, 11, 1, 8},    // the block
              {12, 16, 2, 6, 3, 4},    // the spur's first slice
              {14, 16, 2, 5, 4, 8},    // the spur above it
              {11, 13, 5, 6, 4, 5}});  // the block's tongue, over the spur's first slice
  ASSERT_EQ(p.pieces().size(), 1u);
  const MeshReport& r = p.pieces().front()->report();
  EXPECT_TRUE(r.valid());
  EXPECT_EQ(r.components, 1u);
  EXPECT_EQ(r.vertices, p.pieces().front()->cloud().size());
  EXPECT_EQ(p.pieces().front()->sewing().counts.strategy, 0) << "with the first strategy";
}

TEST(Pipeline, ASlotOneSliceThinIsFilledAndThePieceMeshedAgain) {
  // A disk of bone on five slices; on the middle one, a ring of cortex two voxels thick, open to
  // the outside through a three-voxel gap, round an empty cavity with specks of bone in it. The
  // cavity has bone above and below: a slot one slice thin, whose floor and ceiling fall in one
  // plane. The first mesh crosses itself there; the slot is filled and the piece meshed again.
  LabelGrid labels;
  labels.size = {40, 40, 7};
  labels.voxels.assign(labels.count(), 0);
  for (int k = 1; k < 6; ++k)
    for (int j = 0; j < 40; ++j)
      for (int i = 0; i < 40; ++i) {
        const double r = std::hypot(j - 20.0, i - 20.0);
        const bool inGap = std::abs(j - 20) <= 1 && i > 20;
        if (r <= 12 && (k != 3 || (r >= 10 && !inGap))) labels.at(i, j, k) = 1;
      }
  for (const auto& [j, i] : {std::pair{17, 17}, {23, 22}, {20, 14}})  // the specks
    for (int dj = 0; dj < 2; ++dj)
      for (int di = 0; di < 2; ++di) labels.at(i + di, j + dj, 3) = 1;
  Pipeline p;
  runOnLabels(p, labels);
  ASSERT_EQ(p.pieces().size(), 1u);
  const FragmentMesher& m = *p.pieces().front();
  EXPECT_TRUE(m.report().valid());
  EXPECT_EQ(m.report().components, 1u);
  EXPECT_GT(m.contours().slotVoxelsFilled, 0);
  // A run with nothing changed re-meshes nothing, the retried piece included.
  const FragmentMesher* before = p.pieces().front().get();
  const std::size_t sewn = before->runs()[index(Stage::Sewing)];
  p.run();
  EXPECT_EQ(before, p.pieces().front().get());
  EXPECT_EQ(sewn, p.pieces().front()->runs()[index(Stage::Sewing)]);
}

}  // namespace
}  // namespace fm
