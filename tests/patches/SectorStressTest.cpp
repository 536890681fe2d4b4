// Invariants over many synthetic bones cut into angular sectors, the way the tetra-tree's cones
// cut real contours: every patch must be sound whatever the case mix.
#include "core/patches/IsolatedRuns.h"
#include "core/patches/Patch.h"
#include "tests/patches/PatchInvariants.h"
#include "tests/patches/SyntheticCloud.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace fm::test {
namespace {

/// A wobbly tapered column; between slices branchFrom and branchTo it splits into two columns
/// (a Y), the case mix of a real fragment: one-to-two at the fork, two-to-two above it.
std::vector<SliceLoop> wobblyBone(std::mt19937& rng, int slices, bool fork) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double phase = 2 * std::numbers::pi * u(rng);
  const int forkAt = slices / 2;
  std::vector<SliceLoop> loops;
  auto addLoop = [&](int k, Vec2 centre, double radius) {
    const int n = 16 + static_cast<int>(u(rng) * 40);
    std::vector<Vec2> points;
    for (int p = 0; p < n; ++p) {
      const double a = 2 * std::numbers::pi * p / n;
      const double r = radius * (1.0 + 0.2 * std::sin(3 * a + phase + 0.4 * k));
      points.push_back(centre + r * Vec2(std::cos(a), std::sin(a)));
    }
    loops.push_back({k, points});
  };
  for (int k = 0; k < slices; ++k) {
    const double radius = 8.0 + 4.0 * std::sin(std::numbers::pi * k / slices);
    const Vec2 drift(0.3 * k, 0.15 * k);
    if (fork && k >= forkAt) {
      const double spread = 3.0 + 1.5 * (k - forkAt);
      addLoop(k, drift + Vec2(-spread, 0), 0.6 * radius);
      addLoop(k, drift + Vec2(spread, 0), 0.6 * radius);
    } else {
      addLoop(k, drift, radius);
    }
  }
  return loops;
}

/// Sector clusters by azimuth around the cloud's centroid, below and above its mid-height.
std::vector<std::vector<PointId>> sectorClusters(const PointCloud& cloud, int sectors,
                                                 double offset) {
  Vec3 centroid = Vec3::Zero();
  for (const ContourPoint& p : cloud.points) centroid += p.position;
  centroid /= static_cast<double>(cloud.size());
  std::vector<std::vector<PointId>> clusters(2 * static_cast<std::size_t>(sectors));
  for (PointId id = 0; id < cloud.size(); ++id) {
    const Vec3 d = cloud[id].position - centroid;
    double a = std::atan2(d.y(), d.x()) + offset;
    a = std::fmod(a + 4 * std::numbers::pi, 2 * std::numbers::pi);
    const auto sector = static_cast<std::size_t>(a / (2 * std::numbers::pi) * sectors) %
                        static_cast<std::size_t>(sectors);
    clusters[sector + (d.z() > 0 ? static_cast<std::size_t>(sectors) : 0)].push_back(id);
  }
  return clusters;
}

TEST(SectorStress, EveryPatchOfEverySectorIsSound) {
  std::mt19937 rng(20261213);
  PatchStats total;
  for (int trial = 0; trial < 40; ++trial) {
    GridFrame frame;
    frame.spacing = Vec3(0.8, 0.8, 1.0 + 0.5 * (trial % 4));
    if (trial % 5 == 0) frame.direction = Eigen::Vector3d(1, -1, 1).asDiagonal();
    const PointCloud cloud = makeCloud(wobblyBone(rng, 12 + trial % 7, trial % 2 == 1), frame);
    auto clusters = sectorClusters(cloud, 4 + trial % 5, 0.37 * trial);
    std::vector<PointId> everything(cloud.size());
    for (PointId p = 0; p < cloud.size(); ++p) everything[p] = p;
    {  // the whole bone as one cluster: closed loops throughout, a closed one-to-two at the fork
      const Patch whole = buildPatch(cloud, everything);
      ASSERT_TRUE(isSoundPatch(cloud, whole, everything)) << "trial " << trial;
    }
    if (trial % 3 != 0) {
      const AbsorbResult moved = absorbIsolatedRuns(cloud, clusters, 2);
      total.absorbedRuns += moved.runs;
      total.absorbedPoints += moved.points;
    }
    for (const auto& cluster : clusters) {
      PatchStats stats;
      const Patch patch = buildPatch(cloud, cluster, {}, &stats);
      ASSERT_TRUE(isSoundPatch(cloud, patch, cluster)) << "trial " << trial;
      ASSERT_EQ(stats.nonManifoldEdges, 0u);
      ASSERT_EQ(stats.degenerateDropped, 0u) << "trial " << trial;
      ASSERT_EQ(stats.beyondFinishPoints + stats.isolatedPoints + stats.singleSlicePoints +
                    stats.branchEndPoints,
                stats.uncoveredPoints);  // every unsewn point has exactly one reason
      total.add(stats);
    }
  }
  RecordProperty("uncovered", static_cast<int>(total.uncoveredPoints));
  std::printf("%s", total.summary().c_str());
  EXPECT_LT(total.uncoveredPoints, total.points / 10);
}

}  // namespace
}  // namespace fm::test
