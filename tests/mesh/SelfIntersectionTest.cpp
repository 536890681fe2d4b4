#include "core/mesh/SelfIntersection.h"

#include "core/mesh/Predicates.h"
#include "core/mesh/TriangleIntersection.h"
#include "core/mesh/Validate.h"
#include "tests/mesh/MeshFixtures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <random>

namespace fm {
namespace {

using test::soupOf;
using test::Surface;
using test::tetrahedron;

// Appends @p b to @p a; when @p shared maps an index of b to an index of a, that vertex is
// shared (same index), otherwise b's vertices are new.
Surface join(Surface a, const Surface& b, const std::vector<std::pair<PointId, PointId>>& shared) {
  std::vector<PointId> map(b.points.size());
  for (PointId i = 0; i < b.points.size(); ++i) {
    map[i] = static_cast<PointId>(a.points.size());
    for (auto [from, to] : shared) {
      if (from == i) map[i] = to;
    }
    if (map[i] == a.points.size()) a.points.push_back(b.points[i]);
  }
  for (Triangle t : b.soup.triangles) {
    for (PointId& v : t) v = map[v];
    a.soup.add(t);
  }
  return a;
}

TEST(SelfIntersection, InterpenetratingTetrahedra) {
  // The second tetrahedron's corner (1, 1, 1) is inside the first: its faces x = 1, y = 1 and
  // z = 1 cut the first's slanted face; nothing else meets (the slanted faces are parallel).
  const Surface s = join(tetrahedron(), tetrahedron(Vec3(1, 1, 1)), {});
  const auto pairs = selfIntersectingPairs(s.points, s.soup.triangles);
  const std::vector<std::pair<std::size_t, std::size_t>> expected = {{3, 4}, {3, 5}, {3, 6}};
  EXPECT_EQ(expected, pairs);
  EXPECT_EQ(3u, validate(s.points, s.soup).selfIntersections);
}

TEST(SelfIntersection, TetrahedraSharingOnlyAVertexDoNotIntersect) {
  // The second tetrahedron stands on the apex (0, 0, 6) of the first.
  const Surface s = join(tetrahedron(), tetrahedron(Vec3(0, 0, 6)), {{0, 3}});
  ASSERT_EQ(7u, s.points.size());
  EXPECT_EQ(0u, countSelfIntersections(s.points, s.soup.triangles));
}

TEST(SelfIntersection, TetrahedraSharingOnlyAnEdgeDoNotIntersect) {
  // The second lies in y <= 0, z <= 0 and the first in y >= 0, z >= 0: they share the edge from
  // (0, 0, 0) to (6, 0, 0) and nothing else.
  Surface s = tetrahedron();
  s.points.push_back(Vec3(3, -6, -1));
  s.points.push_back(Vec3(3, -1, -6));
  s.soup.add({0, 4, 1});
  s.soup.add({0, 5, 4});
  s.soup.add({1, 4, 5});
  s.soup.add({0, 1, 5});
  EXPECT_EQ(0u, countSelfIntersections(s.points, s.soup.triangles));
}

TEST(SelfIntersection, AdjacentCubeFacesDoNotIntersect) {
  const Surface c = test::cube();
  EXPECT_EQ(0u, countSelfIntersections(c.points, c.soup.triangles));
}

TEST(SelfIntersection, CoplanarFoldOverSharedEdgeIntersects) {
  const std::vector<Vec3> p = {Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(2, 3, 0), Vec3(1, 1, 0)};
  EXPECT_TRUE(trianglesIntersect(p, {0, 1, 2}, {1, 0, 3}));  // 3 on the same side as 2
  const std::vector<Vec3> q = {Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(2, 3, 0), Vec3(1, -1, 0)};
  EXPECT_FALSE(trianglesIntersect(q, {0, 1, 2}, {1, 0, 3}));  // a flat, unfolded pair
}

TEST(SelfIntersection, CoplanarOverlapAtASharedVertex) {
  const std::vector<Vec3> p = {Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(0, 4, 0),
                               Vec3(4, 1, 0), Vec3(4, 5, 0), Vec3(8, 2, 0)};
  EXPECT_TRUE(trianglesIntersect(p, {0, 1, 2}, {0, 3, 4}));   // sectors overlap near 0
  EXPECT_FALSE(trianglesIntersect(p, {0, 1, 3}, {0, 4, 2}));  // sectors on either side
  // Sectors touching along the ray through 3, which is not a shared edge: the triangles share
  // the segment from 0 to 3.
  EXPECT_TRUE(trianglesIntersect(p, {0, 1, 3}, {0, 5, 4}));
}

TEST(SelfIntersection, NonCoplanarPairsAtASharedVertex) {
  const std::vector<Vec3> p = {Vec3(0, 0, 0), Vec3(4, -2, 0), Vec3(4, 2, 0),  Vec3(2, 0, -3),
                               Vec3(2, 0, 3), Vec3(-4, 0, 3), Vec3(-4, 1, -3)};
  EXPECT_TRUE(trianglesIntersect(p, {0, 1, 2}, {0, 3, 4}));   // a fin through the triangle
  EXPECT_FALSE(trianglesIntersect(p, {0, 1, 2}, {0, 5, 6}));  // a fin on the other side
}

TEST(SelfIntersection, TouchingWithoutSharingCounts) {
  // Two triangles meeting at one point that is a vertex of only one of them by index.
  const std::vector<Vec3> p = {Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(0, 4, 0),
                               Vec3(1, 1, 0), Vec3(1, 1, 5), Vec3(2, 1, 5)};
  EXPECT_TRUE(trianglesIntersect(p, {0, 1, 2}, {3, 4, 5}));
  const std::vector<Vec3> q = {Vec3(0, 0, 0),      Vec3(4, 0, 0), Vec3(0, 4, 0),
                               Vec3(1, 1, 1e-300), Vec3(1, 1, 5), Vec3(2, 1, 5)};
  EXPECT_FALSE(trianglesIntersect(q, {0, 1, 2}, {3, 4, 5}));
}

TEST(SelfIntersection, SphereHasNone) {
  const Surface s = test::uvSphere(10, 24, 48);
  EXPECT_EQ(0u, countSelfIntersections(s.points, s.soup.triangles));
}

TEST(SelfIntersection, DentedSphereIntersectsItself) {
  // Pushing the north pole through the south pole makes its fan cross the far side.
  Surface s = test::uvSphere(10, 12, 16);
  s.points[0] = Vec3(0, 0, -12);
  EXPECT_GT(countSelfIntersections(s.points, s.soup.triangles), 0u);
}

}  // namespace
}  // namespace fm

namespace fm {
namespace {

using test::gridPoints;
using test::randomTriangles;

TEST(SelfIntersection, FromAnIndexFindsThePairsWithANewTriangle) {
  const std::vector<Vec3> p = gridPoints(3);
  std::mt19937 rng(5);
  const std::vector<Triangle> tris = randomTriangles(p, 400, rng);
  const auto all = selfIntersectingPairs(p, tris);
  ASSERT_GT(all.size(), 100u);
  for (std::size_t from : {std::size_t{1}, std::size_t{150}, std::size_t{399}, std::size_t{400}}) {
    std::vector<std::pair<std::size_t, std::size_t>> expected;
    for (const auto& pair : all)
      if (pair.second >= from) expected.push_back(pair);
    EXPECT_EQ(expected, selfIntersectingPairs(p, tris, from)) << "from " << from;
  }
}

TEST(SelfIntersection, SymmetricAndIndependentOfCornerOrder) {
  const std::vector<Vec3> p = gridPoints(3);
  std::mt19937 rng(11);
  const std::vector<Triangle> tris = randomTriangles(p, 300, rng);
  std::size_t hits = 0, pairs = 0;
  for (std::size_t i = 0; i < tris.size(); ++i) {
    for (std::size_t j = i + 1; j < tris.size(); ++j) {
      Triangle a = tris[i], b = tris[j];
      std::array<PointId, 3> sa = a, sb = b;
      std::sort(sa.begin(), sa.end());
      std::sort(sb.begin(), sb.end());
      if (sa == sb) continue;
      const bool hit = trianglesIntersect(p, a, b);
      ASSERT_EQ(hit, trianglesIntersect(p, b, a)) << i << " " << j;
      ASSERT_EQ(hit, trianglesIntersect(p, {a[1], a[2], a[0]}, {b[2], b[1], b[0]}))
          << i << " " << j;
      hits += hit;
      ++pairs;
    }
  }
  // Both outcomes occur plenty, so the checks above were not vacuous.
  EXPECT_GT(hits, pairs / 10);
  EXPECT_LT(hits, pairs);
}

TEST(SelfIntersection, BroadPhaseFindsEveryPair) {
  std::vector<Vec3> p = gridPoints(3);
  for (Vec3& x : p) x *= 3.7;  // splitting planes no longer fall on the grid
  std::mt19937 rng(5);
  const std::vector<Triangle> tris = randomTriangles(p, 200, rng);
  std::vector<std::pair<std::size_t, std::size_t>> brute;
  for (std::size_t i = 0; i < tris.size(); ++i) {
    for (std::size_t j = i + 1; j < tris.size(); ++j) {
      std::array<PointId, 3> sa = tris[i], sb = tris[j];
      std::sort(sa.begin(), sa.end());
      std::sort(sb.begin(), sb.end());
      if (sa != sb && trianglesIntersect(p, tris[i], tris[j])) brute.emplace_back(i, j);
    }
  }
  EXPECT_EQ(brute, selfIntersectingPairs(p, tris));
}

// Past a few thousand triangles the search splits into tasks over the tree's top levels and
// gathers each thread's pairs: the same pairs as a scan of every pair, whole or from an index.
TEST(SelfIntersection, ParallelSearchOfALargeSoupFindsEveryPair) {
  constexpr int kSide = 18;
  const std::vector<Vec3> p = gridPoints(kSide);
  std::mt19937 rng(7);
  const std::vector<Triangle> tris = test::cellTriangles(p, kSide, 6000, rng);
  auto boxesMeet = [&](const Triangle& a, const Triangle& b) {
    for (int k = 0; k < 3; ++k) {
      const double alo = std::min({p[a[0]][k], p[a[1]][k], p[a[2]][k]});
      const double ahi = std::max({p[a[0]][k], p[a[1]][k], p[a[2]][k]});
      const double blo = std::min({p[b[0]][k], p[b[1]][k], p[b[2]][k]});
      const double bhi = std::max({p[b[0]][k], p[b[1]][k], p[b[2]][k]});
      if (ahi < blo || bhi < alo) return false;
    }
    return true;
  };
  std::vector<std::pair<std::size_t, std::size_t>> brute;
  for (std::size_t i = 0; i < tris.size(); ++i)
    for (std::size_t j = i + 1; j < tris.size(); ++j) {
      if (!boxesMeet(tris[i], tris[j])) continue;
      std::array<PointId, 3> sa = tris[i], sb = tris[j];
      std::sort(sa.begin(), sa.end());
      std::sort(sb.begin(), sb.end());
      if (sa != sb && trianglesIntersect(p, tris[i], tris[j])) brute.emplace_back(i, j);
    }
  ASSERT_GT(brute.size(), 1000u);
  EXPECT_EQ(brute, selfIntersectingPairs(p, tris));
  for (std::size_t from : {std::size_t{3000}, std::size_t{5900}}) {  // a tree over all; new only
    std::vector<std::pair<std::size_t, std::size_t>> expected;
    for (const auto& pair : brute)
      if (pair.second >= from) expected.push_back(pair);
    EXPECT_EQ(expected, selfIntersectingPairs(p, tris, from)) << "from " << from;
  }
}

TEST(SelfIntersection, TouchingAtAPointOfAnEdgeCounts) {
  // Corner of one triangle on the interior of an edge of another, no index shared.
  const std::vector<Vec3> p = {Vec3(0, 0, 0), Vec3(4, 0, 0),  Vec3(0, 4, 0),
                               Vec3(2, 0, 0), Vec3(2, -3, 1), Vec3(2, -3, -1)};
  EXPECT_TRUE(trianglesIntersect(p, {0, 1, 2}, {3, 4, 5}));
}

}  // namespace
}  // namespace fm

namespace fm {
namespace {

// The shape of a fragment mesh: slice strips between contours, closed by two flat cap fans of
// long thin triangles lying in the first and last slice planes (exactly coplanar, so every cap
// pair goes down the predicates' exact path).
TEST(SelfIntersection, CappedCylinderHasNone) {
  const int n = 200, rings = 12;
  std::vector<Vec3> p;
  for (int k = 0; k < rings; ++k) {
    for (int j = 0; j < n; ++j) {
      const double a = 2 * std::numbers::pi * j / n;
      p.emplace_back(30 * std::cos(a) + 0.3 * std::sin(7 * a), 30 * std::sin(a), 1.25 * k);
    }
  }
  const auto id = [&](int k, int j) { return static_cast<PointId>(k * n + (j % n)); };
  TriangleSoup soup;
  for (int k = 0; k + 1 < rings; ++k) {
    for (int j = 0; j < n; ++j) {
      soup.add({id(k, j), id(k, j + 1), id(k + 1, j + 1)});
      soup.add({id(k, j), id(k + 1, j + 1), id(k + 1, j)});
    }
  }
  for (int j = 1; j + 1 < n; ++j) {
    soup.add({id(0, 0), id(0, j + 1), id(0, j)});
    soup.add({id(rings - 1, 0), id(rings - 1, j), id(rings - 1, j + 1)});
  }
  const MeshReport r = validate(p, soup);
  EXPECT_TRUE(r.valid());
  EXPECT_EQ(0u, r.selfIntersections);
  EXPECT_EQ(2, r.euler);
  // Folding one cap triangle over its neighbour (a vertex pulled across) is caught.
  p[id(0, 100)] = Vec3(p[id(0, 98)].x() - 1, p[id(0, 98)].y() - 5, 0);
  EXPECT_GT(countSelfIntersections(p, soup.triangles), 0u);
}

// A stack of slices as a CT surface has them: slab triangles between neighbouring slices and
// flat ones on a slice. Most candidate pairs touch across a slice plane, which the search settles
// before the exact test where their corners on the plane cannot meet; the pairs are those of a
// scan of every pair all the same.
TEST(SelfIntersection, SlabSoupFindsEveryPairOfAScan) {
  constexpr int kSide = 5, kSlices = 4;
  std::vector<Vec3> p;
  for (int k = 0; k < kSlices; ++k)
    for (int j = 0; j < kSide; ++j)
      for (int i = 0; i < kSide; ++i) p.emplace_back(0.8633 * i, 0.8633 * j, 1.25 * k);
  std::mt19937 rng(5);
  auto at = [&](int slice) {
    return static_cast<PointId>(kSide * kSide * slice + static_cast<int>(rng() % (kSide * kSide)));
  };
  std::vector<Triangle> tris;
  while (tris.size() < 3000) {
    const int k = static_cast<int>(rng() % (kSlices - 1));
    Triangle t;
    if (rng() % 6 == 0) {  // flat, on slice k or k + 1
      const int on = k + static_cast<int>(rng() % 2);
      t = {at(on), at(on), at(on)};
    } else {
      const int up = static_cast<int>(rng() % 2);  // one or two corners on the upper slice
      t = {at(k), at(k + 1), up ? at(k + 1) : at(k)};
    }
    if (!isDegenerate(p, t)) tris.push_back(t);
  }
  std::vector<std::pair<std::size_t, std::size_t>> brute;
  std::size_t acrossAPlane = 0;
  for (std::size_t i = 0; i < tris.size(); ++i)
    for (std::size_t j = i + 1; j < tris.size(); ++j) {
      std::array<PointId, 3> sa = tris[i], sb = tris[j];
      std::sort(sa.begin(), sa.end());
      std::sort(sb.begin(), sb.end());
      if (sa == sb || !trianglesIntersect(p, tris[i], tris[j])) continue;
      brute.emplace_back(i, j);
      auto zRange = [&](const Triangle& t) {
        return std::minmax({p[t[0]].z(), p[t[1]].z(), p[t[2]].z()});
      };
      const auto [ilo, ihi] = zRange(tris[i]);
      const auto [jlo, jhi] = zRange(tris[j]);
      acrossAPlane += ihi == jlo || jhi == ilo;
    }
  EXPECT_GT(acrossAPlane, 500u);
  EXPECT_EQ(brute, selfIntersectingPairs(p, tris));
}

// Triangles of neighbouring slabs of a CT grid (slices k - 1, k and k, k + 1, spacing 0.8633 mm
// in plane, 1.25 mm between slices) meet only on slice k, where trianglesIntersect() decides in
// 2D. Random lattice triangles in a small box, many sharing corners, must get the 3D test's
// answer in both argument orders.
TEST(SelfIntersection, TouchingAcrossASlicePlaneMatchesThe3dTest) {
  std::vector<Vec3> points;
  for (int k = 0; k < 3; ++k) {
    for (int j = 0; j < 4; ++j) {
      for (int i = 0; i < 4; ++i) points.emplace_back(0.8633 * i, 0.8633 * j, 1.25 * k);
    }
  }
  std::mt19937 rng(11);
  std::uniform_int_distribution<PointId> pick(0, 15);
  auto slabTriangle = [&](int lower, bool flat) {
    Triangle t;
    for (int c = 0; c < 3; ++c) {
      const int level = flat ? lower : lower + (c == 0 ? 0 : (c == 1 ? 1 : int(pick(rng) % 2)));
      t[c] = static_cast<PointId>(16 * level + pick(rng));
    }
    return t;
  };
  auto degenerate = [&](const Triangle& t) {
    return t[0] == t[1] || t[1] == t[2] || t[0] == t[2] ||
           collinear(points[t[0]], points[t[1]], points[t[2]]);
  };
  int met = 0, apart = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Triangle t = slabTriangle(1, trial % 5 == 0);  // slices 1, 2 (or a cap on slice 1)
    const Triangle u = slabTriangle(0, trial % 7 == 0);  // slices 0, 1 (or a cap on slice 0)
    if (degenerate(t) || degenerate(u)) continue;
    const bool expected = detail::trianglesIntersectIn3d(points, t, u);
    ASSERT_EQ(expected, trianglesIntersect(points, t, u)) << "trial " << trial;
    ASSERT_EQ(expected, trianglesIntersect(points, u, t)) << "trial " << trial;
    ++(expected ? met : apart);
  }
  EXPECT_GT(met, 1000);
  EXPECT_GT(apart, 1000);
}

}  // namespace
}  // namespace fm
