#include "core/mesh/Distance.h"

#include "core/geometry/Error.h"

#include "core/mesh/TriangleTree.h"
#include "tests/mesh/MeshFixtures.h"

#include <gtest/gtest.h>

namespace fm {
namespace {

SurfaceView view(const test::Surface& s) {
  return {s.points, s.soup.triangles};
}

TEST(Distance, ClosestPointOnTriangleRegions) {
  const Vec3 a(0, 0, 0), b(4, 0, 0), c(0, 4, 0);
  EXPECT_EQ(Vec3(1, 1, 0), closestPointOnTriangle(Vec3(1, 1, 5), a, b, c));   // face
  EXPECT_EQ(a, closestPointOnTriangle(Vec3(-1, -1, 2), a, b, c));             // vertex
  EXPECT_EQ(Vec3(2, 0, 0), closestPointOnTriangle(Vec3(2, -3, 0), a, b, c));  // edge
  EXPECT_EQ(Vec3(2, 2, 0), closestPointOnTriangle(Vec3(3, 3, 1), a, b, c));   // hypotenuse
  // A degenerate (collinear) triangle behaves as a segment.
  EXPECT_EQ(Vec3(2, 0, 0), closestPointOnTriangle(Vec3(2, 5, 0), a, b, Vec3(2, 0, 0)));
}

TEST(Distance, TreeAgreesWithBruteForce) {
  const test::Surface s = test::uvSphere(10, 16, 32);
  const TriangleTree tree(s.points, s.soup.triangles);
  for (int i = 0; i < 200; ++i) {
    const Vec3 q(std::sin(i * 1.3) * 14, std::cos(i * 0.7) * 13, std::sin(i * 0.31) * 15);
    double best = HUGE_VAL;
    for (const Triangle& t : s.soup.triangles) {
      best = std::min(
          best,
          (closestPointOnTriangle(q, s.points[t[0]], s.points[t[1]], s.points[t[2]]) - q).norm());
    }
    EXPECT_DOUBLE_EQ(best, tree.nearest(q).distance);
  }
}

TEST(Distance, SphereToItselfIsZero) {
  const test::Surface s = test::uvSphere(10, 24, 48);
  const DistanceReport r = surfaceDistance(view(s), view(s), {20000, 7});
  EXPECT_LT(r.hausdorffMm, 1e-12);
  EXPECT_LT(r.meanMm, 1e-12);
  EXPECT_EQ(20000u + s.points.size(), r.samplesA);
}

TEST(Distance, SphereToScaledCopyIsTheOffset) {
  // B = 1.1 A around the centre: the farthest points are B's vertices, 1 mm outside A's
  // (whose nearest point is the vertex itself, A being convex and inscribed in its sphere).
  const test::Surface a = test::uvSphere(10, 24, 48);
  test::Surface b = a;
  for (Vec3& p : b.points) p *= 1.1;
  const DistanceReport r = surfaceDistance(view(a), view(b), {20000, 7});
  EXPECT_NEAR(1.0, r.hausdorffMm, 1e-12);
  EXPECT_NEAR(1.0, r.maxBToAMm, 1e-12);
  EXPECT_LE(r.maxAToBMm, 1.0 + 1e-12);
  EXPECT_GT(r.meanMm, 0.9);
  EXPECT_LT(r.meanMm, 1.0);
  // Deterministic: the same seed gives the same numbers.
  const DistanceReport again = surfaceDistance(view(a), view(b), {20000, 7});
  EXPECT_EQ(r.meanMm, again.meanMm);
}

TEST(Distance, FarthestSampleIsWhereTheSurfacesPartMost) {
  // B is A with one vertex pulled 3 mm out: the farthest sample of B is that vertex, and the
  // farthest sample of A lies within the region under it.
  const test::Surface a = test::uvSphere(10, 24, 48);
  test::Surface b = a;
  const PointId pulled = 200;
  const Vec3 original = b.points[pulled];
  b.points[pulled] = original * 1.3;
  const DistanceReport r = surfaceDistance(view(a), view(b), {20000, 7});
  EXPECT_EQ(b.points[pulled], r.farthestOnB);
  EXPECT_NEAR(r.maxBToAMm, r.hausdorffMm, 1e-12);
  EXPECT_GT(r.maxBToAMm, 2.5);
  EXPECT_LT((r.farthestOnA - original).norm(), 5.0);
}

TEST(Distance, EmptySurfaceIsAnInputError) {
  const test::Surface a = test::tetrahedron();
  const test::Surface none;
  EXPECT_THROW(surfaceDistance(view(a), view(none)), InputError);
}

}  // namespace
}  // namespace fm
