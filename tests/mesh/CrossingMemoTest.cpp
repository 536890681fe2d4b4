#include "core/mesh/CrossingMemo.h"

#include "core/mesh/SelfIntersection.h"
#include "tests/mesh/MeshFixtures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <thread>
#include <vector>

namespace fm {
namespace {

// Triangles with corners on a 4x4x4 integer grid: they touch, share corners and cross one
// another everywhere, so a memo that carried a wrong pair, or missed one, shows.
std::vector<Vec3> gridPoints() {
  return test::gridPoints(4);
}
using test::randomTriangles;

// A soup changed every way a re-sew changes one, and more: a third of the triangles taken out,
// new ones added, the rest shuffled and their corners rotated or reversed, one that crosses
// others repeated twice, a degenerate one added.
std::vector<Triangle> changed(const std::vector<Vec3>& p, std::vector<Triangle> tris,
                              const std::vector<std::pair<std::size_t, std::size_t>>& crossing,
                              std::mt19937& rng) {
  const Triangle crosser = tris[crossing.front().first];
  std::vector<Triangle> out;
  for (std::size_t i = 0; i < tris.size(); ++i) {
    if (i % 3 == 1) continue;
    Triangle t = tris[i];
    if (i % 5 == 0) t = {t[1], t[2], t[0]};
    if (i % 7 == 0) t = {t[2], t[1], t[0]};
    out.push_back(t);
  }
  for (const Triangle& t : randomTriangles(p, 120, rng)) out.push_back(t);
  out.push_back(crosser);
  out.push_back({crosser[2], crosser[0], crosser[1]});
  out.push_back({0, 1, 2});  // collinear: skipped by the search, as by the memo
  std::shuffle(out.begin(), out.end(), rng);
  return out;
}

TEST(CrossingMemo, AChangedSoupGetsTheFullSearchsPairs) {
  const std::vector<Vec3> p = gridPoints();
  std::mt19937 rng(3);
  for (int trial = 0; trial < 5; ++trial) {
    const std::vector<Triangle> a = randomTriangles(p, 400, rng);
    const auto pairsA = selfIntersectingPairs(p, a);
    ASSERT_GT(pairsA.size(), 100u);
    const CrossingMemo memo = CrossingMemo::of(p, a, pairsA);
    ASSERT_FALSE(memo.empty());
    const std::vector<Triangle> b = changed(p, a, pairsA, rng);
    std::size_t held = 0;
    const auto pairsB = memo.pairs(p, b, &held);
    EXPECT_EQ(selfIntersectingPairs(p, b), pairsB) << "trial " << trial;
    // Most of b came from a: the memo answered for them (the test is not a full search).
    EXPECT_GT(held, b.size() / 2);
    EXPECT_LT(held, b.size());
  }
}

TEST(CrossingMemo, UpdateFollowsASoupThroughItsChanges) {
  const std::vector<Vec3> p = gridPoints();
  std::mt19937 rng(8);
  std::vector<Triangle> soup = randomTriangles(p, 300, rng);
  CrossingMemo memo;
  EXPECT_TRUE(memo.empty());
  EXPECT_EQ(selfIntersectingPairs(p, soup), memo.update(p, soup));
  EXPECT_EQ(memo.lastHeld(), 0u) << "an empty memo searches in full";
  EXPECT_EQ(selfIntersectingPairs(p, soup), memo.update(p, soup));
  EXPECT_EQ(memo.lastHeld(), soup.size()) << "the same soup: every triangle held";
  for (int step = 0; step < 4; ++step) {
    soup = changed(p, soup, selfIntersectingPairs(p, soup), rng);
    EXPECT_EQ(selfIntersectingPairs(p, soup), memo.update(p, soup)) << "step " << step;
  }
}

TEST(CrossingMemo, OtherPositionsAreSearchedInFull) {
  std::vector<Vec3> p = gridPoints();
  std::mt19937 rng(13);
  const std::vector<Triangle> tris = randomTriangles(p, 300, rng);
  const CrossingMemo memo = CrossingMemo::of(p, tris, selfIntersectingPairs(p, tris));
  p[21] += Vec3(0.25, 0.5, -0.75);  // one point moved: its triangles cross other ones now
  std::size_t held = 1;
  EXPECT_EQ(selfIntersectingPairs(p, tris), memo.pairs(p, tris, &held));
  EXPECT_EQ(held, 0u);
  std::vector<Vec3> fewer(p.begin(), p.end() - 1);  // a point less, the triangles still in range
  std::vector<Triangle> inRange;
  for (const Triangle& t : tris)
    if (std::max({t[0], t[1], t[2]}) < fewer.size()) inRange.push_back(t);
  EXPECT_EQ(selfIntersectingPairs(fewer, inRange), memo.pairs(fewer, inRange, &held));
  EXPECT_EQ(held, 0u);
}

TEST(CrossingMemo, SignedZerosAreOneCoordinateAndInfinitiesMakeNoMemo) {
  std::vector<Vec3> p = gridPoints();  // coordinates 0..3: many zeros
  std::mt19937 rng(21);
  const std::vector<Triangle> tris = randomTriangles(p, 300, rng);
  CrossingMemo memo;
  memo.update(p, tris);
  for (Vec3& x : p)
    for (int k = 0; k < 3; ++k)
      if (x[k] == 0.0) x[k] = -0.0;
  EXPECT_EQ(selfIntersectingPairs(p, tris), memo.update(p, tris));
  EXPECT_EQ(memo.lastHeld(), tris.size()) << "-0 and +0 are the same positions";
  // An infinite corner: the predicates' answer may depend on a pair's corner order there, so
  // no memo is made over it and every call searches in full.
  p[5].y() = HUGE_VAL;
  EXPECT_TRUE(CrossingMemo::of(p, tris, selfIntersectingPairs(p, tris)).empty());
  EXPECT_EQ(selfIntersectingPairs(p, tris), memo.update(p, tris));
  EXPECT_TRUE(memo.empty());
  EXPECT_EQ(selfIntersectingPairs(p, tris), memo.update(p, tris));
  EXPECT_EQ(memo.lastHeld(), 0u);
}

TEST(CrossingMemo, RepeatedCornersAndRepeatedTrianglesInEitherSoup) {
  const std::vector<Vec3> p = gridPoints();
  std::mt19937 rng(34);
  std::vector<Triangle> a = randomTriangles(p, 250, rng);
  const auto pairsA = selfIntersectingPairs(p, a);
  ASSERT_FALSE(pairsA.empty());
  const Triangle crosser = a[pairsA.front().second];
  a.push_back(crosser);  // the memo's soup holds one corner set twice, and a repeated index
  a.push_back({crosser[1], crosser[0], crosser[2]});
  a.push_back({7, 7, 9});
  const CrossingMemo memo = CrossingMemo::of(p, a, selfIntersectingPairs(p, a));
  std::vector<Triangle> b(a.begin() + 40, a.end());
  b.push_back({9, 7, 9});
  b.push_back(crosser);
  for (const Triangle& t : randomTriangles(p, 30, rng)) b.push_back(t);
  std::shuffle(b.begin(), b.end(), rng);
  std::size_t held = 0;
  EXPECT_EQ(selfIntersectingPairs(p, b), memo.pairs(p, b, &held));
  EXPECT_GT(held, 200u);
}

TEST(CrossingMemo, EmptySoups) {
  const std::vector<Vec3> p = gridPoints();
  std::mt19937 rng(55);
  const std::vector<Triangle> tris = randomTriangles(p, 50, rng);
  const CrossingMemo ofNothing = CrossingMemo::of(p, {}, {});
  EXPECT_TRUE(ofNothing.pairs(p, {}).empty());
  EXPECT_EQ(selfIntersectingPairs(p, tris), ofNothing.pairs(p, tris));
  const CrossingMemo memo = CrossingMemo::of(p, tris, selfIntersectingPairs(p, tris));
  EXPECT_TRUE(memo.pairs(p, {}).empty());
}

// Many triangles, a few of them new: the search meets a tree over the new ones with every
// held triangle's box (the path for a re-sew), and the pairs come from several threads; the
// memo is asked from four threads at once, as the sewing's run ahead and its caller do.
TEST(CrossingMemo, AFewNewTrianglesInALargeCrowdedSoupFromSeveralThreads) {
  constexpr int kSide = 16;
  const std::vector<Vec3> p = test::gridPoints(kSide);
  std::mt19937 rng(89);
  auto cellTriangles = [&](std::size_t n) { return test::cellTriangles(p, kSide, n, rng); };
  std::vector<Triangle> soup = cellTriangles(6000);
  const auto before = selfIntersectingPairs(p, soup);
  ASSERT_GT(before.size(), 1000u);
  const CrossingMemo memo = CrossingMemo::of(p, soup, before);
  const std::vector<Triangle> fresh = cellTriangles(60);
  for (std::size_t i = 0; i < fresh.size(); ++i) soup[97 * i] = fresh[i];
  const auto expected = selfIntersectingPairs(p, soup);
  std::vector<CrossingMemo::Pairs> got(4);
  std::vector<std::size_t> held(4);
  std::vector<std::thread> threads;
  for (std::size_t k = 0; k < got.size(); ++k)
    threads.emplace_back([&, k] { got[k] = memo.pairs(p, soup, &held[k]); });
  for (std::thread& t : threads) t.join();
  for (std::size_t k = 0; k < got.size(); ++k) {
    EXPECT_EQ(expected, got[k]) << "thread " << k;
    EXPECT_GT(8 * (soup.size() - held[k]), 0u);
    EXPECT_LT(8 * (soup.size() - held[k]), soup.size()) << "the few-new path";
  }
}

TEST(CrossingMemo, IndicesPastItsKeysLeaveItEmpty) {
  const std::vector<Vec3> p = gridPoints();
  const std::vector<Triangle> tris = {{0, 1, 5}, {0, 1, PointId{1} << 21}};
  EXPECT_TRUE(CrossingMemo::of(p, tris, {}).empty());
}

// Past a few thousand triangles the searches run in parallel, and the memo's lookups too: a
// sphere of 11 520 triangles, then its north pole pushed through the south pole.
TEST(CrossingMemo, ALargeSurfaceChangedInOnePlace) {
  test::Surface s = test::uvSphere(10, 60, 96);
  CrossingMemo memo;
  ASSERT_TRUE(memo.update(s.points, s.soup.triangles).empty());
  s.points[0] = Vec3(0, 0, -12);
  const auto crossing = selfIntersectingPairs(s.points, s.soup.triangles);
  ASSERT_GT(crossing.size(), 0u);
  // New positions: a full search, which the memo then holds.
  EXPECT_EQ(crossing, memo.update(s.points, s.soup.triangles));
  EXPECT_EQ(memo.lastHeld(), 0u);
  // The pole's fan taken out: the memo answers for the rest, and drops the fan's pairs.
  std::vector<Triangle> withoutFan;
  for (const Triangle& t : s.soup.triangles)
    if (t[0] != 0 && t[1] != 0 && t[2] != 0) withoutFan.push_back(t);
  ASSERT_LT(withoutFan.size(), s.soup.triangles.size());
  EXPECT_EQ(selfIntersectingPairs(s.points, withoutFan), memo.update(s.points, withoutFan));
  EXPECT_EQ(memo.lastHeld(), withoutFan.size());
}

}  // namespace
}  // namespace fm
