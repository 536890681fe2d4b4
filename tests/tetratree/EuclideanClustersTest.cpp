#include "core/tetratree/EuclideanClusters.h"

#include "core/geometry/Error.h"
#include "core/tetratree/TetraTree.h"
#include "tests/tetratree/SyntheticClouds.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

namespace fm {
namespace {

/// Points at the given positions, as one contour loop (clusters ignore connectivity).
PointCloud cloudOf(const std::vector<Vec3>& positions) {
  PointCloud cloud;
  const auto n = static_cast<PointId>(positions.size());
  for (PointId i = 0; i < n; ++i) {
    cloud.points.push_back(
        ContourPoint{positions[i], Vec2::Zero(), 0, 0, (i + n - 1) % n, (i + 1) % n});
  }
  cloud.contourStart.push_back(n);
  return cloud;
}

std::vector<PointId> allIds(const PointCloud& cloud) {
  std::vector<PointId> ids(cloud.size());
  std::iota(ids.begin(), ids.end(), PointId{0});
  return ids;
}

/// A chain of n points along x with the given step (mm), starting at x0.
std::vector<Vec3> chain(int n, double step, double x0 = 0.0) {
  std::vector<Vec3> p;
  for (int i = 0; i < n; ++i) p.emplace_back(x0 + step * i, 0.0, 0.0);
  return p;
}

TEST(EuclideanClusters, TwoGroupsFartherApartThanTheThreshold) {
  std::vector<Vec3> points = chain(10, 1.0);                        // x = 0..9
  for (const Vec3& p : chain(10, 1.0, 12.01)) points.push_back(p);  // gap 3.01 mm
  const PointCloud cloud = cloudOf(points);
  const auto clusters = euclideanClusters(cloud, allIds(cloud), 3.0);
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_EQ(clusters[0], (std::vector<PointId>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_EQ(clusters[1], (std::vector<PointId>{10, 11, 12, 13, 14, 15, 16, 17, 18, 19}));
  EXPECT_EQ(euclideanClusters(cloud, allIds(cloud), 3.02).size(), 1u);
}

TEST(EuclideanClusters, ChainJustUnderTheThresholdIsOneCluster) {
  const PointCloud cloud = cloudOf(chain(200, 2.99));
  EXPECT_EQ(euclideanClusters(cloud, allIds(cloud), 3.0).size(), 1u);
  // "Closer than": a chain at exactly the threshold falls apart into single points.
  const PointCloud exact = cloudOf(chain(50, 3.0));
  EXPECT_EQ(euclideanClusters(exact, allIds(exact), 3.0).size(), 50u);
}

TEST(EuclideanClusters, OutputOrderIsCanonical) {
  // Interleaved ids: even ids near x = 0, odd ids near x = 100; given shuffled, with a third
  // group whose smallest id comes between.
  std::vector<Vec3> points;
  for (int i = 0; i < 20; ++i) points.emplace_back(i % 2 == 0 ? 0.1 * i : 100 + 0.1 * i, 0, 0);
  points[5] = Vec3(50, 0, 0);
  points[7] = Vec3(50.5, 0, 0);
  const PointCloud cloud = cloudOf(points);
  std::vector<PointId> ids = allIds(cloud);
  std::mt19937 rng(3);
  std::shuffle(ids.begin(), ids.end(), rng);
  const auto clusters = euclideanClusters(cloud, ids, ClusterOptions{1.0});
  ASSERT_EQ(clusters.size(), 3u);
  EXPECT_EQ(clusters[0], (std::vector<PointId>{0, 2, 4, 6, 8, 10, 12, 14, 16, 18}));
  EXPECT_EQ(clusters[1], (std::vector<PointId>{1, 3, 9, 11, 13, 15, 17, 19}));
  EXPECT_EQ(clusters[2], (std::vector<PointId>{5, 7}));
}

TEST(EuclideanClusters, OnlyTheGivenIdsTakePart) {
  // Point 1 bridges 0 and 2; without it they are apart.
  const PointCloud cloud = cloudOf({Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(4, 0, 0)});
  EXPECT_EQ(euclideanClusters(cloud, allIds(cloud), 2.5).size(), 1u);
  const std::vector<PointId> ends{0, 2};
  const auto clusters = euclideanClusters(cloud, ends, 2.5);
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_EQ(clusters[0], std::vector<PointId>{0});
  EXPECT_EQ(clusters[1], std::vector<PointId>{2});
  EXPECT_TRUE(euclideanClusters(cloud, std::span<const PointId>{}, 2.5).empty());
  EXPECT_THROW(euclideanClusters(cloud, ends, 0.0), InputError);
}

TEST(EuclideanClusters, MatchesBruteForceOnRandomPoints) {
  const PointCloud cloud = test::randomCloud(3000, 9);
  const std::vector<PointId> ids = allIds(cloud);
  const double threshold = 4.0;
  // Union-find over all pairs.
  std::vector<PointId> parent(ids.size());
  std::iota(parent.begin(), parent.end(), PointId{0});
  auto find = [&](PointId a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (PointId a = 0; a < cloud.size(); ++a) {
    for (PointId b = a + 1; b < cloud.size(); ++b) {
      if ((cloud[a].position - cloud[b].position).norm() < threshold) {
        parent[std::max(find(a), find(b))] = std::min(find(a), find(b));
      }
    }
  }
  std::vector<std::vector<PointId>> expected;
  std::vector<int> slot(ids.size(), -1);
  for (PointId a = 0; a < cloud.size(); ++a) {
    const PointId r = find(a);
    if (slot[r] < 0) {
      slot[r] = static_cast<int>(expected.size());
      expected.emplace_back();
    }
    expected[slot[r]].push_back(a);
  }
  const auto clusters = euclideanClusters(cloud, ids, threshold);
  EXPECT_GT(clusters.size(), 10u);  // the threshold makes a nontrivial clustering
  EXPECT_EQ(clusters, expected);
}

TEST(EuclideanClusters, PerLeafClustersPartitionTheLeaf) {
  const PointCloud bone = test::longBone();
  const TetraTree tree = TetraTree::build(bone);
  std::size_t total = 0;
  for (const NodeId leaf : tree.leaves()) {
    std::size_t inLeaf = 0;
    for (const auto& c : euclideanClusters(bone, tree.points(leaf), ClusterOptions{})) {
      inLeaf += c.size();
      for (const PointId p : c) ASSERT_EQ(tree.leafOf(p), leaf);
    }
    EXPECT_EQ(inLeaf, tree.node(leaf).pointCount());
    total += inLeaf;
  }
  EXPECT_EQ(total, bone.size());
}

TEST(EuclideanClusters, ScanSpecificThreshold) {
  GridFrame frame;
  frame.spacing = Vec3(0.7, 0.7, 3.0);
  EXPECT_DOUBLE_EQ(clusterOptionsFor(frame).distanceMm, 4.5);
  frame.spacing = Vec3(0.8, 0.6, 0.5);
  EXPECT_DOUBLE_EQ(clusterOptionsFor(frame).distanceMm, 1.5);
}

}  // namespace
}  // namespace fm
