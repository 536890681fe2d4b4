#include "core/tetratree/TetraCone.h"

#include "tests/tetratree/SyntheticClouds.h"

#include <gtest/gtest.h>

#include <numbers>
#include <vector>

namespace fm {
namespace {

/// Every cone of the uniform subdivision down to `level` (octants are level 1).
std::vector<TetraCone> uniformCones(int level) {
  const auto octants = TetraCone::octants();
  std::vector<TetraCone> cones(octants.begin(), octants.end());
  for (int l = 1; l < level; ++l) {
    std::vector<TetraCone> next;
    for (const TetraCone& c : cones) {
      for (const TetraCone& k : c.children()) next.push_back(k);
    }
    cones = std::move(next);
  }
  return cones;
}

int holders(const std::vector<TetraCone>& cones, const Vec3& d) {
  int n = 0;
  for (const TetraCone& c : cones) n += c.contains(d) ? 1 : 0;
  return n;
}

TEST(TetraCone, OctantsCoverTheSphere) {
  double sum = 0.0;
  for (const TetraCone& c : TetraCone::octants()) {
    EXPECT_NEAR(c.solidAngle(), std::numbers::pi / 2, 1e-12);
    sum += c.solidAngle();
  }
  EXPECT_NEAR(sum, 4 * std::numbers::pi, 1e-9);
}

TEST(TetraCone, ChildrenSolidAnglesSumToParent) {
  for (int level = 1; level <= 4; ++level) {
    for (const TetraCone& c : uniformCones(level)) {
      double sum = 0.0;
      for (const TetraCone& k : c.children()) sum += k.solidAngle();
      EXPECT_NEAR(sum, c.solidAngle(), 1e-9);
    }
  }
  double total = 0.0;
  for (const TetraCone& c : uniformCones(6)) total += c.solidAngle();
  EXPECT_NEAR(total, 4 * std::numbers::pi, 1e-9);
}

TEST(TetraCone, RandomDirectionsLandInExactlyOneCone) {
  std::mt19937 rng(7);
  const auto octants = TetraCone::octants();
  const std::vector<TetraCone> roots(octants.begin(), octants.end());
  for (int i = 0; i < 100000; ++i) {
    const Vec3 d = test::randomDirection(rng);
    ASSERT_EQ(holders(roots, d), 1);
    ASSERT_TRUE(roots[TetraCone::octantOf(d)].contains(d));
  }
  // Children of a few cones at several levels: directions inside the parent land in exactly one
  // child (the one childOf names), directions outside in none.
  const std::vector<TetraCone> level3 = uniformCones(3);
  for (const std::size_t which : {0u, 17u, 100u, 127u}) {
    const TetraCone& parent = level3[which];
    const auto kidsArray = parent.children();
    const std::vector<TetraCone> kids(kidsArray.begin(), kidsArray.end());
    int inside = 0;
    for (int i = 0; i < 200000; ++i) {
      const Vec3 d = test::randomDirection(rng);
      if (parent.contains(d)) {
        ++inside;
        ASSERT_EQ(holders(kids, d), 1);
        ASSERT_TRUE(kids[TetraCone::childOf(kidsArray, d)].contains(d));
      } else {
        ASSERT_EQ(holders(kids, d), 0);
      }
    }
    EXPECT_GT(inside, 500);  // the sample really probes the cone
  }
}

TEST(TetraCone, DirectionsOnFacePlanesLandInExactlyOneCone) {
  // The hardest directions: the cones' own vertices (where up to 6 cones meet), the midpoints of
  // their edges and faces, and the apex itself.
  const std::vector<TetraCone> level4 = uniformCones(4);
  std::vector<Vec3> probes{Vec3::Zero()};
  for (const TetraCone& c : uniformCones(5)) {
    for (int i = 0; i < 3; ++i) {
      probes.push_back(c.vertex(i));
      probes.push_back(c.vertex(i) + c.vertex((i + 1) % 3));
    }
    probes.push_back(c.vertex(0) + c.vertex(1) + c.vertex(2));
  }
  for (int level = 1; level <= 4; ++level) {
    const std::vector<TetraCone> cones = level == 4 ? level4 : uniformCones(level);
    for (const Vec3& d : probes) ASSERT_EQ(holders(cones, d), 1) << d.transpose();
  }
}

TEST(TetraCone, DirectionsARoundingOffVerticesLandInExactlyOneCone) {
  // Vertex and edge-midpoint rays scaled by non-dyadic factors: rounding leaves each probe a few
  // ulps off the ray, where up to six planes pass within rounding distance. A rounded dot product
  // then gives sign patterns no direction has (no cone, or two); the exact sign does not.
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> scale(0.01, 100.0);
  const std::vector<TetraCone> level5 = uniformCones(5);
  std::vector<Vec3> probes;
  for (std::size_t c = 0; c < level5.size(); ++c) {
    for (int i = 0; i < 3; ++i) {
      const Vec3& v = level5[c].vertex(i);
      const Vec3 mid = v + level5[c].vertex((i + 1) % 3);
      for (int k = 0; k < 3; ++k) {
        probes.push_back(v * scale(rng));
        probes.push_back(mid * scale(rng));
        Vec3 nudged = v * scale(rng);
        for (int a = 0; a < 3; ++a) {
          if (rng() % 2) nudged[a] = std::nextafter(nudged[a], rng() % 2 ? 1e300 : -1e300);
        }
        probes.push_back(nudged);
      }
    }
  }
  int failures = 0;
  for (const Vec3& d : probes) failures += holders(level5, d) != 1 ? 1 : 0;
  EXPECT_EQ(failures, 0) << "of " << probes.size() << " probes";
}

TEST(TetraCone, FacesOnAParentPlaneShareItsNormalBitForBit) {
  for (const TetraCone& parent : uniformCones(3)) {
    const auto kids = parent.children();
    for (int corner = 0; corner < 3; ++corner) {
      // Corner child i keeps the parent's two faces through vertex i: faces i+1 and i+2.
      for (const int f : {(corner + 1) % 3, (corner + 2) % 3}) {
        EXPECT_EQ(kids[corner].faceNormal(f), parent.faceNormal(f));
        EXPECT_EQ(kids[corner].faceInside(f), parent.faceInside(f));
      }
    }
  }
}

TEST(TetraCone, AxisIsInsideAndOctantAxisIsTheDiagonal) {
  const auto octants = TetraCone::octants();
  EXPECT_LT((octants[0].axis() - Vec3(1, 1, 1).normalized()).norm(), 1e-15);
  EXPECT_LT((octants[7].axis() - Vec3(-1, -1, -1).normalized()).norm(), 1e-15);
  for (const TetraCone& c : uniformCones(4)) {
    EXPECT_TRUE(c.contains(c.axis()));
    for (int i = 0; i < 3; ++i) EXPECT_GT(c.axis().dot(c.unitVertex(i)), 0.5);
  }
}

}  // namespace
}  // namespace fm
