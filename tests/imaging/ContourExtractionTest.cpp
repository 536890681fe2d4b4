#include "core/imaging/ContourExtraction.h"

#include "LabelMaps.h"
#include "SameContours.h"
#include "core/geometry/InclusionTest.h"
#include "core/phantom/Phantom.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fm {
namespace {

using test::labelMap;

ContourOptions voxelPieces() {
  ContourOptions o;
  o.minPieceVoxels = 1;
  return o;
}
ContourOptions simplified(double toleranceMm) {
  ContourOptions o;
  o.simplifyToleranceMm = toleranceMm;
  return o;
}

/// One coordinate integral, the other at .5: a marching-squares vertex on a pixel edge midpoint.
bool onEdgeMidpoint(const Vec2& g) {
  const double fi = g.x() - std::floor(g.x()), fj = g.y() - std::floor(g.y());
  return (fi == 0.0 && fj == 0.5) || (fi == 0.5 && fj == 0.0);
}

TEST(ContourExtraction, SingleVoxelGivesADiamondAroundIt) {
  const auto labels = labelMap({{"...", ".1.", "..."}, {"...", "...", "..."}});
  const auto fragments = extractContours(*labels, voxelPieces());
  ASSERT_EQ(fragments.size(), 1u);
  ASSERT_EQ(fragments[0].contours.size(), 1u);
  const Contour& c = fragments[0].contours[0];
  EXPECT_EQ(c.slice, 0);
  ASSERT_EQ(c.points.size(), 4u);
  EXPECT_GT(signedArea(c.grid), 0.0) << "outer contours run counter-clockwise";
  EXPECT_DOUBLE_EQ(signedArea(c.grid), 0.5);
  for (const Vec2& g : c.grid) {
    EXPECT_TRUE(onEdgeMidpoint(g)) << g.transpose();
    EXPECT_NEAR((g - Vec2(1, 1)).norm(), 0.5, 1e-12);
  }
}

TEST(ContourExtraction, RingKeepsOuterAndRemovesInnerContour) {
  // The hole is not filled here (a label map is taken as given): its contour is inner.
  const auto labels =
      labelMap({{".......", ".11111.", ".1...1.", ".1...1.", ".1...1.", ".11111.", "......."}});
  const auto fragments = extractContours(*labels, {});
  ASSERT_EQ(fragments.size(), 1u);
  EXPECT_EQ(fragments[0].contours.size(), 1u);
  EXPECT_EQ(fragments[0].inner.size(), 1u);
  EXPECT_EQ(fragments[0].voxels, 16);
  // The outer contour of a 5x5 square: 5 midpoints per side.
  EXPECT_EQ(fragments[0].contours[0].points.size(), 20u);
  EXPECT_DOUBLE_EQ(signedArea(fragments[0].contours[0].grid), 25.0 - 0.5);
}

TEST(ContourExtraction, IslandInsideAHoleIsRemovedToo) {
  const auto labels = labelMap({{".........", ".1111111.", ".1.....1.", ".1..1..1.", ".1.....1.",
                                 ".1111111.", "........."}});
  ContourOptions options;
  options.minPieceVoxels = 1;
  const auto fragments = extractContours(*labels, options);
  // The island is its own piece, and on its own it is an outer contour.
  ASSERT_EQ(fragments.size(), 2u);
  EXPECT_EQ(fragments[0].contours.size(), 1u);
  EXPECT_EQ(fragments[0].inner.size(), 1u);
  EXPECT_EQ(fragments[1].piece, 1);
  EXPECT_EQ(fragments[1].voxels, 1);
}

TEST(ContourExtraction, NestedContoursOfOneSliceAreFilteredByInclusion) {
  auto square = [](double x0, double y0, double side) {
    Contour c;
    for (const Vec2& v :
         {Vec2(x0, y0), Vec2(x0 + side, y0), Vec2(x0 + side, y0 + side), Vec2(x0, y0 + side)}) {
      c.grid.push_back(v);
      c.points.emplace_back(v.x(), v.y(), 0);
    }
    return c;
  };
  std::vector<Contour> inner;
  // Given smallest first: order must not matter.
  const auto kept = keepOuterContours(
      {square(3, 3, 1), square(20, 0, 5), square(2, 2, 4), square(0, 0, 10)}, &inner);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(inner.size(), 2u);
  EXPECT_DOUBLE_EQ(std::abs(signedArea(kept[0].grid)), 100.0);
  EXPECT_DOUBLE_EQ(std::abs(signedArea(kept[1].grid)), 25.0);
}

TEST(ContourExtraction, PiecesAndLabelsAreSeparateAndDiagonalsConnect) {
  const auto labels = labelMap(
      {{"11...22", "11...22", ".......", "1......"}, {"11.....", ".1.....", ".......", "......."}});
  ContourOptions options;
  options.minPieceVoxels = 1;
  const auto fragments = extractContours(*labels, options);
  ASSERT_EQ(fragments.size(), 3u);
  EXPECT_EQ(fragments[0].label, 1);
  EXPECT_EQ(fragments[0].piece, 0);
  EXPECT_EQ(fragments[0].voxels, 7);
  EXPECT_EQ(fragments[1].label, 1);
  EXPECT_EQ(fragments[1].piece, 1);
  EXPECT_EQ(fragments[1].voxels, 1);
  EXPECT_EQ(fragments[2].label, 2);
  // Both slices of the first piece, sorted by slice.
  ASSERT_EQ(fragments[0].contours.size(), 2u);
  EXPECT_EQ(fragments[0].contours[0].slice, 0);
  EXPECT_EQ(fragments[0].contours[1].slice, 1);
  options.labels = {2};
  EXPECT_EQ(extractContours(*labels, options).size(), 1u);
}

TEST(ContourExtraction, PiecesJoinDiagonalsWithinASliceAndFacesBetweenSlices) {
  // Slice 0: a pixel pair touching at a corner (one region for marching squares). Slice 1: a
  // pixel over the first (a face between slices: the same piece), and one that touches the
  // second only along an edge across the slices (its contour never overlaps theirs: a piece of
  // its own). Slice 2: a pixel touching slice 1's lone pixel only at a corner (its own piece).
  const auto labels = labelMap({{"1....", ".1...", ".....", "....."},
                                {"1....", "..1..", ".....", "....."},
                                {".....", ".....", "...1.", "....."}});
  const auto pieces = labelPieces(*labels, voxelPieces());
  ASSERT_EQ(pieces.size(), 3u);
  EXPECT_EQ(pieces[0].voxels, 3);
  EXPECT_EQ(pieces[1].voxels, 1);
  EXPECT_EQ(pieces[2].voxels, 1);
  // The big piece's mesh-to-be: one contour per slice, the two of slice 0 joined into one.
  const auto fragments = extractContours(*labels, voxelPieces());
  ASSERT_EQ(fragments.size(), 3u);
  EXPECT_EQ(fragments[0].contours.size(), 2u);
}

TEST(ContourExtraction, PiecesComeLargestFirstThenInRasterOrder) {
  // Three pieces of one slice: two of two voxels (rows 0 and 2) and a lone voxel (row 0).
  const auto labels = labelMap({{"11...1", "......", "....11"}});
  const auto pieces = labelPieces(*labels, voxelPieces());
  ASSERT_EQ(pieces.size(), 3u);
  EXPECT_EQ(pieces[0].voxels, 2);
  EXPECT_EQ(pieces[1].voxels, 2);
  EXPECT_EQ(pieces[2].voxels, 1);
  EXPECT_LT(pieces[0].offset[1], pieces[1].offset[1]) << "equal sizes keep their raster order";
  EXPECT_LT(pieces[2].offset[1], pieces[1].offset[1]);
  for (std::size_t p = 0; p < pieces.size(); ++p) EXPECT_EQ(pieces[p].piece, int(p));
  ContourOptions options = voxelPieces();
  options.minPieceVoxels = 2;  // the lone voxel goes
  const auto kept = labelPieces(*labels, options);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept[0].offset, pieces[0].offset);
  EXPECT_EQ(kept[1].offset, pieces[1].offset);
}

TEST(ContourExtraction, PhysicalCoordinatesFollowTheGrid) {
  const auto labels = labelMap({{"...", ".1.", "..."}, {"...", ".1.", "..."}}, Vec3(0.5, 0.5, 2.0));
  const auto fragments = extractContours(*labels, voxelPieces());
  ASSERT_EQ(fragments[0].contours.size(), 2u);
  const Contour& top = fragments[0].contours[1];
  for (std::size_t v = 0; v < top.points.size(); ++v) {
    EXPECT_DOUBLE_EQ(top.points[v].x(), 0.5 * top.grid[v].x());
    EXPECT_DOUBLE_EQ(top.points[v].y(), 0.5 * top.grid[v].y());
    EXPECT_DOUBLE_EQ(top.points[v].z(), 2.0);
  }
}

TEST(ContourExtraction, SimplificationKeepsASubsetOfThePoints) {
  std::vector<std::string> rows(12, std::string(12, '.'));
  for (int j = 1; j < 11; ++j) rows[j] = "." + std::string(10, '1') + ".";
  const auto labels = labelMap({rows});
  const auto all = extractContours(*labels, {});
  const auto simple = extractContours(*labels, simplified(0.4));
  ASSERT_EQ(all[0].contours.size(), 1u);
  const auto& full = all[0].contours[0].grid;
  const auto& kept = simple[0].contours[0].grid;
  EXPECT_LT(kept.size(), full.size());
  for (const Vec2& g : kept) EXPECT_NE(std::find(full.begin(), full.end(), g), full.end());
}

/// A 7 x 7 square on slices 0 and 2; on slice 1 the same square with a slot cut in from its right
/// side, three rows high, to one voxel from its left side (its mouth is column 7).
std::vector<std::vector<std::string>> slottedBlock() {
  const std::vector<std::string> full = {".........", ".1111111.", ".1111111.",
                                         ".1111111.", ".1111111.", ".1111111.",
                                         ".1111111.", ".1111111.", "........."};
  std::vector<std::string> slot = full;
  for (int j = 3; j <= 5; ++j) slot[j] = ".1.......";
  return {full, slot, full};
}

double sliceArea(const FragmentContours& f, int slice) {
  double area = 0;
  for (const Contour& c : f.contours)
    if (c.slice == slice) area += signedArea(c.grid);
  return area;
}

/// The contours of the one piece of @p labels, with the slots at @p seeds filled.
FragmentContours slotted(const LabelImage& labels, int depth, std::vector<VoxelIndex> seeds) {
  ContourOptions options;
  options.slotFillDepth = depth;
  const std::vector<PieceMask> pieces = labelPieces(labels, options);
  EXPECT_EQ(pieces.size(), 1u);
  return contoursOfPiece(pieces.at(0), gridFrameOf(labels), options, 1, seeds);
}

TEST(ContourExtraction, DeepOneSliceSlotIsFilledAndItsMouthKept) {
  const auto labels = labelMap(slottedBlock());  // its piece mask's index is the label map's
  const FragmentContours asGiven = slotted(*labels, 2, {});
  EXPECT_EQ(asGiven.slotVoxelsFilled, 0) << "no seed, no slot filled";
  // Depth 2: a slot voxel whose 3 x 3 neighbourhood is bone on both neighbouring slices is
  // filled; the mouth column, at the squares' edge, stays a notch the walls can slope into.
  const FragmentContours deep = slotted(*labels, 2, {{4, 4, 1}});
  EXPECT_EQ(deep.slotVoxelsFilled, 15);
  EXPECT_DOUBLE_EQ(sliceArea(deep, 1) - sliceArea(asGiven, 1), 15.0);
  EXPECT_DOUBLE_EQ(sliceArea(deep, 0), sliceArea(asGiven, 0));
  EXPECT_EQ(deep.voxels, asGiven.voxels) << "the piece's voxels are the label map's";
  // Depth 1 fills every voxel with bone above and below, the mouth too.
  const FragmentContours all = slotted(*labels, 1, {{4, 4, 1}});
  EXPECT_EQ(all.slotVoxelsFilled, 18);
  EXPECT_DOUBLE_EQ(sliceArea(all, 1), sliceArea(all, 0));
  // Depth 5 needs a 9 x 9 neighbourhood of bone, larger than the squares; depth 0 is off.
  EXPECT_EQ(slotted(*labels, 5, {{4, 4, 1}}).slotVoxelsFilled, 0);
  EXPECT_EQ(slotted(*labels, 0, {{4, 4, 1}}).slotVoxelsFilled, 0);
  // A seed away from the slot, or on another slice, fills nothing.
  EXPECT_EQ(slotted(*labels, 1, {{2, 1, 1}}).slotVoxelsFilled, 0);
  EXPECT_EQ(slotted(*labels, 1, {{4, 4, 0}, {4, 4, 2}}).slotVoxelsFilled, 0);
}

TEST(ContourExtraction, HolesAndEndSlicesAreNotSlots) {
  // The middle slice's hole is enclosed (only its outer contour counts anyway), and the end
  // slices have a neighbour on one side only.
  const std::vector<std::string> full = {".......", ".11111.", ".11111.", ".11111.",
                                         ".11111.", ".11111.", "......."};
  const std::vector<std::string> ring = {".......", ".11111.", ".1...1.", ".1...1.",
                                         ".1...1.", ".11111.", "......."};
  EXPECT_EQ(slotted(*labelMap({full, ring, full}), 1, {{3, 3, 1}}).slotVoxelsFilled, 0);
  EXPECT_EQ(slotted(*labelMap({ring, full, ring}), 1, {{3, 3, 0}, {3, 3, 2}}).slotVoxelsFilled, 0);
}

TEST(ContourExtraction, ParallelSlicesGiveTheSerialContours) {
  PhantomOptions o;
  o.kind = PhantomKind::Mixed;
  o.size = {96, 96, 48};
  o.spacingMm = Vec3(0.9, 0.9, 1.6);
  const auto labels = toItkImage(makePhantom(o).truth);
  ContourOptions options;
  options.minPieceVoxels = 1;  // specks too: pieces with a single slice
  const auto serial = extractContours(*labels, options, 1);
  ASSERT_GE(serial.size(), 4u);
  for (int threads : {2, 3, 8, 0}) {
    SCOPED_TRACE(threads);
    test::expectSameContours(extractContours(*labels, options, threads), serial);
  }
  options.simplifyToleranceMm = 0.5;
  test::expectSameContours(extractContours(*labels, options, 2),
                           extractContours(*labels, options, 1));
}

}  // namespace
}  // namespace fm
