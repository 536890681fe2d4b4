// The boundary walks the polish of stray fans re-fills along (core/sewing/BoundaryLoop.h).
#include "core/sewing/BoundaryLoop.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace fm {
namespace {

// A square 0..3 (counter-clockwise) round a square hole 4..7, in eight triangles.
const std::vector<Triangle> kAnnulus = {{0, 1, 5}, {0, 5, 4}, {1, 2, 6}, {1, 6, 5},
                                        {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};

TEST(BoundaryLoop, ADiskHasOneLoopInItsTrianglesOrder) {
  const std::vector<Triangle> square = {{0, 1, 2}, {0, 2, 3}};
  const auto loop = boundaryLoop(square);
  ASSERT_TRUE(loop);
  ASSERT_EQ(4u, loop->size());
  // Any rotation of 0 1 2 3, never the reverse.
  const auto at = std::find(loop->begin(), loop->end(), PointId{0});
  ASSERT_NE(loop->end(), at);
  std::vector<PointId> fromZero(at, loop->end());
  fromZero.insert(fromZero.end(), loop->begin(), at);
  EXPECT_EQ((std::vector<PointId>{0, 1, 2, 3}), fromZero);
  EXPECT_TRUE(loopRuns(*loop, boundaryHalfEdges(square)));
  const std::vector<PointId> reversed{0, 3, 2, 1};
  EXPECT_FALSE(loopRuns(reversed, boundaryHalfEdges(square)));
}

TEST(BoundaryLoop, TwoLoopsOrAPinchedBoundaryHaveNoWalk) {
  EXPECT_FALSE(boundaryLoop(kAnnulus));
  const std::vector<Triangle> bowtie = {{0, 1, 2}, {0, 3, 4}};  // meet at point 0 only
  EXPECT_FALSE(boundaryLoop(bowtie));
  EXPECT_FALSE(boundaryLoop(std::vector<Triangle>{}));
}

TEST(BoundaryLoop, ALoopWithASlitRunsAlongTheRimAndTheHoleItJoins) {
  const auto edges = boundaryHalfEdges(kAnnulus);
  ASSERT_EQ(8u, edges.size());
  // Round the rim, in along the slit 0-4, round the hole the other way, and out again.
  const std::vector<PointId> slit{0, 1, 2, 3, 0, 4, 7, 6, 5, 4};
  EXPECT_TRUE(loopRuns(slit, edges));
  // The hole walked the wrong way, or the rim alone, is not this fill's boundary.
  const std::vector<PointId> wrongWay{0, 1, 2, 3, 0, 4, 5, 6, 7, 4};
  EXPECT_FALSE(loopRuns(wrongWay, edges));
  const std::vector<PointId> rim{0, 1, 2, 3};
  EXPECT_FALSE(loopRuns(rim, edges));
}

TEST(BoundaryLoop, LoopsOfAnAnnulusAndOfTwoDisks) {
  // The annulus: its outer square as its triangles run it, its hole the other way round.
  const auto rings = boundaryLoops(kAnnulus);
  ASSERT_TRUE(rings);
  ASSERT_EQ(2u, rings->size());
  // Together they run exactly the boundary half-edges, each loop in its triangles' direction.
  std::vector<std::pair<PointId, PointId>> walked;
  for (const auto& loop : *rings)
    for (std::size_t i = 0; i < loop.size(); ++i)
      walked.emplace_back(loop[i], loop[(i + 1) % loop.size()]);
  std::sort(walked.begin(), walked.end());
  EXPECT_EQ(boundaryHalfEdges(kAnnulus), walked);
  std::vector<std::vector<PointId>> sorted = *rings;
  for (auto& loop : sorted)
    std::rotate(loop.begin(), std::min_element(loop.begin(), loop.end()), loop.end());
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ((std::vector<PointId>{0, 1, 2, 3}), sorted[0]);
  EXPECT_EQ((std::vector<PointId>{4, 7, 6, 5}), sorted[1]);
  EXPECT_FALSE(boundaryLoop(kAnnulus)) << "not one loop";
  // Two disks apart: two loops; two triangles touching at a corner: no simple loops.
  const std::vector<Triangle> apart = {{0, 1, 2}, {3, 4, 5}};
  const auto two = boundaryLoops(apart);
  ASSERT_TRUE(two);
  EXPECT_EQ(2u, two->size());
  const std::vector<Triangle> bowtie = {{0, 1, 2}, {0, 3, 4}};
  EXPECT_FALSE(boundaryLoops(bowtie));
  EXPECT_FALSE(boundaryLoops(std::vector<Triangle>{}));
}

TEST(BoundaryLoop, APinchedBoundaryIsWalkedFanByFan) {
  // Two triangles meeting at point 0 only: cut apart there, two loops, one fan more.
  const std::vector<Triangle> bowtie = {{0, 1, 2}, {0, 3, 4}};
  const auto cut = pinchedBoundaryLoops(bowtie);
  ASSERT_TRUE(cut);
  EXPECT_EQ(1u, cut->extraFans);
  EXPECT_EQ(std::vector<PointId>{0}, cut->pinches);
  ASSERT_EQ(2u, cut->loops.size());
  // Each fan's way into 0 is followed by its own way out (2 -> 0 -> 1), never by the other
  // fan's (2 -> 0 -> 3, a figure eight whose fill would leave 0 pinched).
  std::vector<std::vector<PointId>> sorted = cut->loops;
  for (auto& loop : sorted)
    std::rotate(loop.begin(), std::min_element(loop.begin(), loop.end()), loop.end());
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ((std::vector<PointId>{0, 1, 2}), sorted[0]);
  EXPECT_EQ((std::vector<PointId>{0, 3, 4}), sorted[1]);
  // A fan of two triangles round 0 and a third touching it at 0: the fan is one, with one way
  // in and one way out.
  const std::vector<Triangle> fanAndOne = {{0, 1, 2}, {0, 2, 3}, {0, 4, 5}};
  const auto two = pinchedBoundaryLoops(fanAndOne);
  ASSERT_TRUE(two);
  EXPECT_EQ(1u, two->extraFans);
  ASSERT_EQ(2u, two->loops.size());
  EXPECT_EQ(4u + 3u, two->loops[0].size() + two->loops[1].size());
  // A band whose two ends meet at 0: one disk, its one loop through 0 twice (in from 3 and out
  // to 5 at one end, in from 4 and out to 1 at the other).
  const std::vector<Triangle> band = {{0, 1, 4}, {1, 2, 4}, {4, 2, 5}, {2, 3, 5}, {5, 3, 0}};
  const auto once = pinchedBoundaryLoops(band);
  ASSERT_TRUE(once);
  EXPECT_EQ(1u, once->extraFans);
  ASSERT_EQ(1u, once->loops.size());
  std::vector<PointId> walk = once->loops[0];
  std::rotate(walk.begin(), std::find(walk.begin(), walk.end(), PointId{1}), walk.end());
  EXPECT_EQ((std::vector<PointId>{1, 2, 3, 0, 5, 4, 0}), walk);
  EXPECT_FALSE(boundaryLoops(band)) << "its boundary is no simple loop";
  // No pinch: the loops of boundaryLoops, and no fan more.
  const auto annulus = pinchedBoundaryLoops(kAnnulus);
  ASSERT_TRUE(annulus);
  EXPECT_EQ(0u, annulus->extraFans);
  EXPECT_EQ(2u, annulus->loops.size());
  // Two triangles running one edge the same way are no surface to walk.
  EXPECT_FALSE(pinchedBoundaryLoops(std::vector<Triangle>{{0, 1, 2}, {0, 1, 3}}));
  EXPECT_FALSE(pinchedBoundaryLoops(std::vector<Triangle>{}));
}

}  // namespace
}  // namespace fm
