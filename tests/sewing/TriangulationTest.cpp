// Exact counts of the sewing primitives on tiny hand-made inputs.
#include "core/mesh/Validate.h"
#include "core/sewing/ChainStrip.h"
#include "core/sewing/EarClipping.h"
#include "core/sewing/MinAreaTriangulation.h"
#include "core/sewing/SlabHoles.h"
#include "tests/sewing/ContourStacks.h"

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fm {
namespace {

PointCloud oneLoop(std::vector<Vec2> mm, int slice = 0) {
  return test::makeStackCloud({{slice, std::move(mm)}}, {1, 1, 1});
}

std::vector<PointId> ids(std::size_t n) {
  std::vector<PointId> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<PointId>(i);
  return v;
}

double signedAreaZ(const PointCloud& cloud, const std::vector<Triangle>& tris) {
  double s = 0;
  for (const Triangle& t : tris)
    s += (cloud[t[1]].position - cloud[t[0]].position)
             .cross(cloud[t[2]].position - cloud[t[0]].position)
             .z();
  return s / 2;
}

TEST(EarClip, SquareWithCollinearPointsKeepsOrientationAndArea) {
  // 4 x 4 square with a point in the middle of every side: 8 vertices, 6 triangles, none flat.
  const PointCloud cloud =
      oneLoop({{0, 0}, {2, 0}, {4, 0}, {4, 2}, {4, 4}, {2, 4}, {0, 4}, {0, 2}});
  const auto tris = earClip(cloud, ids(8));
  ASSERT_TRUE(tris);
  EXPECT_EQ(6u, tris->size());
  EXPECT_EQ(0u, countDegenerateTriangles(positionsOf(cloud), *tris));
  EXPECT_DOUBLE_EQ(16.0, signedAreaZ(cloud, *tris));
  std::vector<PointId> cw = ids(8);
  std::reverse(cw.begin(), cw.end());
  const auto down = earClip(cloud, cw);
  ASSERT_TRUE(down);
  EXPECT_DOUBLE_EQ(-16.0, signedAreaZ(cloud, *down));
}

TEST(EarClip, ConcaveCShapeIsTiledWithoutOverlap) {
  const PointCloud cloud =
      oneLoop({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 2}, {3, 2}, {3, 3}, {0, 3}});  // a "C", area 7
  const auto tris = earClip(cloud, ids(8));
  ASSERT_TRUE(tris);
  EXPECT_EQ(6u, tris->size());
  EXPECT_DOUBLE_EQ(7.0, signedAreaZ(cloud, *tris));
  for (const Triangle& t : *tris) {
    EXPECT_GT((cloud[t[1]].position - cloud[t[0]].position)
                  .cross(cloud[t[2]].position - cloud[t[0]].position)
                  .z(),
              0.0);
  }
}

TEST(EarClip, AKeyholedHoleIsLeftOpen) {
  // The 4 x 4 square (ids 0..7) with a 1 x 1 hole (ids 8..11, counter-clockwise) joined by a
  // bridge from (0, 2) to (1.5, 1.5) walked both ways: the hole clockwise between two visits of
  // each bridge end. 14 corners: 12 triangles covering 16 - 1 mm^2, none over the hole.
  const PointCloud cloud =
      test::makeStackCloud({{0, {{0, 0}, {2, 0}, {4, 0}, {4, 2}, {4, 4}, {2, 4}, {0, 4}, {0, 2}}},
                            {0, {{1.5, 1.5}, {2.5, 1.5}, {2.5, 2.5}, {1.5, 2.5}}}},
                           {1, 1, 1});
  const std::vector<PointId> loop{0, 1, 2, 3, 4, 5, 6, 7, 8, 11, 10, 9, 8, 7};
  const auto tris = earClip(cloud, loop);
  ASSERT_TRUE(tris);
  EXPECT_EQ(12u, tris->size());
  EXPECT_DOUBLE_EQ(15.0, signedAreaZ(cloud, *tris));
  for (const Triangle& t : *tris) {
    const Vec3 c = (cloud[t[0]].position + cloud[t[1]].position + cloud[t[2]].position) / 3;
    EXPECT_FALSE(c.x() > 1.5 && c.x() < 2.5 && c.y() > 1.5 && c.y() < 2.5);
  }
}

TEST(EarClip, ACutThatIsAlreadyAnEdgeIsNotTaken) {
  const PointCloud cloud = oneLoop({{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  const auto forbid = [](PointId x, PointId y) {
    return [x, y](PointId a, PointId b) { return (a == x && b == y) || (a == y && b == x); };
  };
  const auto tris = earClip(cloud, ids(4), forbid(1, 3));
  ASSERT_TRUE(tris);
  ASSERT_EQ(2u, tris->size());
  for (const Triangle& t : *tris) {
    EXPECT_TRUE(std::find(t.begin(), t.end(), PointId{0}) != t.end() &&
                std::find(t.begin(), t.end(), PointId{2}) != t.end())
        << "the other diagonal, 0-2, is the one left";
  }
  EXPECT_FALSE(earClip(cloud, ids(4), [](PointId, PointId) { return true; }));
}

TEST(EarClip, RefusesZeroArea) {
  const PointCloud cloud = oneLoop({{0, 0}, {1, 0}, {2, 0}});
  EXPECT_FALSE(earClip(cloud, ids(3)));
}

TEST(MinArea, QuadPicksTheShorterDiagonalOfAFoldedQuad) {
  // A quad folded along the diagonal 0-2 has less area than split along 1-3.
  const std::vector<Vec3> pts{{0, 0, 0}, {1, 0, 1}, {2, 0, 0}, {1, 1, 0}};
  FragmentContours fragment;
  Contour c;
  for (const Vec3& p : pts) {
    c.points.push_back(p);
    c.grid.push_back(p.head<2>());
  }
  fragment.contours.push_back(c);
  const PointCloud cloud = makePointCloud(fragment);
  const auto tris = minAreaTriangulation(cloud, ids(4), nullptr);
  ASSERT_TRUE(tris);
  ASSERT_EQ(2u, tris->size());
  const auto forbid02 = minAreaTriangulation(
      cloud, ids(4), [](PointId a, PointId b) { return (a == 0 && b == 2) || (a == 2 && b == 0); });
  ASSERT_TRUE(forbid02);
  for (const Triangle& t : *forbid02)
    EXPECT_TRUE(std::find(t.begin(), t.end(), 1) != t.end() &&
                std::find(t.begin(), t.end(), 3) != t.end());
  EXPECT_FALSE(minAreaTriangulation(cloud, ids(4), [](PointId, PointId) { return true; }));
}

TEST(MinArea, AWeightRulesTrianglesOutAndPricesTheRest) {
  // A square: by area either diagonal does, and on the tie the search keeps the split along
  // 1-3, triangles (0, 1, 3) and (1, 2, 3). A weight that forbids (0, 1, 3) leaves the split
  // along 0-2; one pricing (1, 2, 3) high does too; one forbidding a triangle of each split
  // leaves none. The weight is asked by loop position: on the loop 1, 2, 3, 0 position triple
  // (0, 1, 2) is triangle (1, 2, 3).
  const PointCloud cloud = oneLoop({{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  constexpr double kNever = std::numeric_limits<double>::infinity();
  auto splitAlong = [](const std::vector<Triangle>& tris, PointId a, PointId b) {
    return std::all_of(tris.begin(), tris.end(), [&](const Triangle& t) {
      return std::find(t.begin(), t.end(), a) != t.end() &&
             std::find(t.begin(), t.end(), b) != t.end();
    });
  };
  const auto plain = minAreaTriangulation(cloud, ids(4), nullptr);
  ASSERT_TRUE(plain);
  EXPECT_TRUE(splitAlong(*plain, 1, 3));
  const auto forbid013 =
      minAreaTriangulation(cloud, ids(4), nullptr, [](std::size_t i, std::size_t k, std::size_t j) {
        return i == 0 && k == 1 && j == 3 ? kNever : 1.0;
      });
  ASSERT_TRUE(forbid013);
  EXPECT_TRUE(splitAlong(*forbid013, 0, 2));
  const auto price123 =
      minAreaTriangulation(cloud, ids(4), nullptr, [](std::size_t i, std::size_t k, std::size_t j) {
        return i == 1 && k == 2 && j == 3 ? 10.0 : 1.0;
      });
  ASSERT_TRUE(price123);
  EXPECT_TRUE(splitAlong(*price123, 0, 2));
  EXPECT_FALSE(
      minAreaTriangulation(cloud, ids(4), nullptr, [](std::size_t i, std::size_t k, std::size_t j) {
        return (i == 0 && k == 1 && j == 2) || (i == 0 && k == 1 && j == 3) ? kNever : 1.0;
      }));
  const std::vector<PointId> rotated{1, 2, 3, 0};
  const auto byPosition = minAreaTriangulation(cloud, rotated, nullptr,
                                               [](std::size_t i, std::size_t k, std::size_t j) {
                                                 return i == 0 && k == 1 && j == 2 ? kNever : 1.0;
                                               });
  ASSERT_TRUE(byPosition);
  EXPECT_TRUE(splitAlong(*byPosition, 0, 2)) << "triangle (1, 2, 3) is not used";
}

// A chain of 5 points on slice 0 (ids 0..4) under a chain of 3 on slice 1 (ids 5..7).
struct TwoChains {
  PointCloud cloud;
  std::vector<PointId> lower, upper;
};
TwoChains fiveOverThree() {
  return {test::makeStackCloud(
              {{0, {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}}}, {1, {{0, 0.2}, {2, 0.2}, {4, 0.2}}}},
              {1, 1, 1}),
          {0, 1, 2, 3, 4},
          {5, 6, 7}};
}

TEST(ChainStrip, UsesEveryChainEdgeOnceAndBothEndRungs) {
  // 4 + 2 = 6 triangles.
  const auto [cloud, lower, upper] = fiveOverThree();
  const auto tris = tileChains(cloud, lower, upper, nullptr, 1000);
  ASSERT_TRUE(tris);
  EXPECT_EQ(6u, tris->size());
  // Greedy gives the same count.
  const auto greedy = tileChains(cloud, lower, upper, nullptr, 1);
  ASSERT_TRUE(greedy);
  EXPECT_EQ(6u, greedy->size());
  // Boundary of the strip: 4 + 2 chain edges and the 2 end rungs.
  EXPECT_EQ(8u, countBoundaryEdges(*tris));
}

TEST(ChainStrip, ExtraCostSteersTheOptimalTilingRoundAForbiddenTriangle) {
  const auto [cloud, lower, upper] = fiveOverThree();
  const auto free = tileChains(cloud, lower, upper, nullptr, 1000);
  ASSERT_TRUE(free);
  // Forbid the first triangle of the least-area tiling: another tiling of 6 triangles without it.
  const Triangle banned = free->front();
  const auto steered = tileChains(cloud, lower, upper, nullptr, 1000, [&](const Triangle& t) {
    return t == banned ? std::numeric_limits<double>::infinity() : 0.0;
  });
  ASSERT_TRUE(steered);
  EXPECT_EQ(6u, steered->size());
  EXPECT_EQ(steered->end(), std::find(steered->begin(), steered->end(), banned));
  EXPECT_EQ(8u, countBoundaryEdges(*steered));
  // Forbidding every triangle leaves no tiling.
  EXPECT_FALSE(tileChains(cloud, lower, upper, nullptr, 1000,
                          [](const Triangle&) { return std::numeric_limits<double>::infinity(); }));
}

TEST(ChainStrip, AFreeLeastAreaTilingIsReturnedAfterAskingOnlyItsOwnTriangles) {
  const auto [cloud, lower, upper] = fiveOverThree();
  const auto free = tileChains(cloud, lower, upper, nullptr, 1000);
  ASSERT_TRUE(free);
  // A cost on triangles the least-area tiling does not use changes nothing, and the cost is
  // asked of its 6 triangles only (the full search asks of every candidate: 2 n m = 16 here).
  std::vector<Triangle> asked;
  const auto same = tileChains(cloud, lower, upper, nullptr, 1000, [&](const Triangle& t) {
    asked.push_back(t);
    return std::find(free->begin(), free->end(), t) == free->end() ? 1e9 : 0.0;
  });
  ASSERT_TRUE(same);
  EXPECT_EQ(*free, *same);
  EXPECT_EQ(*free, asked);
}

// A ring of two whole contours keyholed at their closest points (one above the other): both
// chains pass their first point twice. Pelvis 002 with the contour tolerance has this one, a
// kite of 4 points under a one-voxel diamond: the least-area tiling fanned the kite from one
// diamond point and the diamond from the kite's first point, using their rung twice each way,
// so the ring was refused and the two contours were capped apart as a shell of their own.
TEST(ChainStrip, ARingOfTwoKeyholedContoursUsesEachRungOnce) {
  static constexpr double kPixel = 0.748;
  auto mm = [](std::vector<Vec2> grid) {
    for (Vec2& p : grid) p *= kPixel;
    return grid;
  };
  const PointCloud cloud = test::makeStackCloud(
      {{0, mm({{2.5, 1.5}, {0, 1}, {2.5, 0.5}, {3, 1}})},   // ids 0-3, counter-clockwise
       {1, mm({{0.5, 1.5}, {0, 1}, {0.5, 0.5}, {1, 1}})}},  // ids 4-7
      {kPixel, kPixel, 0.8});
  const std::vector<PointId> lower{1, 2, 3, 0, 1}, upper{5, 6, 7, 4, 5};
  const auto tris = tileChains(cloud, lower, upper, nullptr, 1000);
  ASSERT_TRUE(tris);
  EXPECT_EQ(8u, tris->size());
  // Manifold: the two contours' 8 edges are its boundary, the keyhole's rung is used once each
  // way, every other rung once each way too.
  EXPECT_EQ(0u, countNonManifoldEdges(*tris));
  EXPECT_EQ(0u, countInconsistentEdges(*tris));
  EXPECT_EQ(8u, countBoundaryEdges(*tris));
}

TEST(SlabHoles, GapBesideOnePatchIsOneLoopOfBothChainsAndItsRungs) {
  // Two octagons on slices 0 and 1 (ids 0..7 and 8..15); a patch sews lower 0..3 to upper 8..11.
  std::vector<Vec2> octagon;
  for (int i = 0; i < 8; ++i)
    octagon.emplace_back(10 * std::cos(i * 0.785398), 10 * std::sin(i * 0.785398));
  const PointCloud cloud = test::makeStackCloud({{0, octagon}, {1, octagon}}, {1, 1, 1});
  const std::vector<PointId> lower{0, 1, 2, 3}, upper{8, 9, 10, 11};
  const auto patch = tileChains(cloud, lower, upper, nullptr, 1000);
  ASSERT_TRUE(patch);
  const std::vector<int> owner(patch->size(), 0);
  const std::vector<std::uint32_t> lo{0}, hi{1};
  const std::vector<SlabHole> holes = findSlabHoles(cloud, 0, lo, hi, *patch, owner);
  ASSERT_EQ(1u, holes.size());
  EXPECT_TRUE(holes[0].closed);
  EXPECT_EQ(std::vector<int>{0}, holes[0].patches);
  // Lower chain 3 -> 4 -> ... -> 0 forward, rung up to 8, upper chain 8 -> 15 -> ... -> 11
  // backward, rung down to 3.
  std::vector<PointId> loop = holes[0].loop;
  std::rotate(loop.begin(), std::find(loop.begin(), loop.end(), PointId{3}), loop.end());
  EXPECT_EQ((std::vector<PointId>{3, 4, 5, 6, 7, 0, 8, 15, 14, 13, 12, 11}), loop);

  // Below the first slice every contour is one whole loop, clockwise (a bottom cap).
  const std::vector<SlabHole> below = findSlabHoles(cloud, -1, {}, lo, {}, {});
  ASSERT_EQ(1u, below.size());
  std::vector<PointId> cap = below[0].loop;
  std::rotate(cap.begin(), std::find(cap.begin(), cap.end(), PointId{0}), cap.end());
  EXPECT_EQ((std::vector<PointId>{0, 7, 6, 5, 4, 3, 2, 1}), cap);
}

}  // namespace
}  // namespace fm
