#include "core/tetratree/TetraTree.h"

#include "core/geometry/Error.h"
#include "tests/tetratree/SyntheticClouds.h"
#include "tests/tetratree/TreeInvariants.h"

#include <gtest/gtest.h>

#include <numbers>
#include <set>

namespace fm {
namespace {

using test::expectTreeInvariants;

TetraTreeOptions scannerAxes(std::size_t maxLeafPoints = 1500, int maxDepth = 7) {
  TetraTreeOptions o;
  o.principalAxes = false;
  o.maxLeafPoints = maxLeafPoints;
  o.maxDepth = maxDepth;
  return o;
}

TetraTreeOptions adaptive(std::size_t maxLeafPoints, int maxDepth = 7) {
  TetraTreeOptions o;
  o.maxLeafPoints = maxLeafPoints;
  o.maxDepth = maxDepth;
  return o;
}

TEST(TetraTree, EightCornersGoToTheirOctants) {
  PointCloud cloud;
  for (int k = 0; k < 8; ++k) {
    const Vec3 p((k & 1) ? -1 : 1, (k & 2) ? -2 : 2, (k & 4) ? -3 : 3);
    cloud.points.push_back(ContourPoint{p, Vec2::Zero(), 0, 0, PointId(k), PointId(k)});
  }
  const TetraTree tree = TetraTree::build(cloud, scannerAxes());
  ASSERT_EQ(tree.nodes().size(), 9u);
  EXPECT_EQ(tree.depth(), 1);
  for (PointId p = 0; p < 8; ++p) {
    EXPECT_EQ(tree.leafOf(p), 1 + p);
    EXPECT_EQ(tree.node(1 + p).pointCount(), 1u);
  }
  expectTreeInvariants(tree, cloud);
}

TEST(TetraTree, PartitionOnSyntheticClouds) {
  test::LongBoneShape jittered;
  jittered.jitter = 0.05;
  const std::vector<std::pair<const char*, PointCloud>> clouds = {
      {"circles", test::ellipseStack(40, 20, 20, 90)},
      {"ellipses", test::ellipseStack(60, 30, 12, 120, 0.6)},
      {"long bone", test::longBone()},
      {"long bone, jittered", test::longBone(jittered)},
      {"random 1", test::randomCloud(20000, 1)},
      {"random 2", test::randomCloud(5000, 2)},
  };
  for (const auto& [name, cloud] : clouds) {
    SCOPED_TRACE(name);
    for (const TetraTreeOptions& o :
         {TetraTreeOptions{}, adaptive(200), adaptive(50, 5), scannerAxes(300)}) {
      const TetraTree tree = TetraTree::build(cloud, o);
      expectTreeInvariants(tree, cloud);
    }
  }
}

TEST(TetraTree, PartitionWithPointsOnConePlanesAndAtTheApex) {
  const PointCloud cloud = test::latticePairs(6);  // 13^3 points, the origin first
  for (const int depth : {1, 3, 6}) {
    const TetraTree tree = TetraTree::build(cloud, scannerAxes(10, depth));
    ASSERT_EQ(tree.frame().apex, Vec3::Zero());  // the ties below are real ties
    expectTreeInvariants(tree, cloud);
    // The apex point follows the tie rule: perturbed to (+eps, +eps^2, +eps^3), octant 0.
    EXPECT_EQ(tree.pathTo(0)[1], 1u);
  }
}

TEST(TetraTree, DegenerateClouds) {
  PointCloud empty;
  const TetraTree none = TetraTree::build(empty);
  EXPECT_EQ(none.nodes().size(), 9u);
  expectTreeInvariants(none, empty);

  PointCloud same;
  for (PointId i = 0; i < 50; ++i) {
    same.points.push_back(ContourPoint{Vec3(3, 4, 5), Vec2::Zero(), 0, 0, i, i});
  }
  const TetraTree apexOnly = TetraTree::build(same, adaptive(10));
  // Every point is at the apex: one leaf at the deepest level holds them all, by the tie rule.
  EXPECT_EQ(apexOnly.depth(), 7);
  EXPECT_EQ(apexOnly.node(apexOnly.leafOf(0)).pointCount(), 50u);
  expectTreeInvariants(apexOnly, same);
}

TEST(TetraTree, UniformSubdivisionHasExactNodeCounts) {
  const PointCloud cloud = test::randomCloud(100000, 3);
  const TetraTree tree = TetraTree::build(cloud, adaptive(0, 4));
  EXPECT_EQ(tree.nodes().size(), 1u + 8u + 32u + 128u + 512u);
  EXPECT_EQ(tree.leaves().size(), 512u);
  EXPECT_EQ(tree.depth(), 4);
}

TEST(TetraTree, RotatingTheInputKeepsEveryPointsLeaf) {
  test::LongBoneShape shape;
  shape.jitter = 0.05;
  const PointCloud bone = test::longBone(shape);
  const PointCloud cloud = test::randomCloud(20000, 4);
  std::mt19937 rng(11);
  for (const PointCloud* input : {&bone, &cloud}) {
    const TetraTree reference = TetraTree::build(*input, adaptive(300));
    ASSERT_GT(reference.leaves().size(), 40u);
    for (int r = 0; r < 5; ++r) {
      const Eigen::Matrix3d R = test::randomRotation(rng);
      const Vec3 t(100.0 * r - 200.0, 37.5, -12.0 * r);
      const TetraTree rotated = TetraTree::build(test::transformed(*input, R, t), adaptive(300));
      ASSERT_EQ(rotated.nodes().size(), reference.nodes().size());
      int moved = 0;
      for (PointId p = 0; p < input->size(); ++p) moved += rotated.leafOf(p) != reference.leafOf(p);
      EXPECT_EQ(moved, 0) << "rotation " << r;
      EXPECT_LT((rotated.frame().axes - R * reference.frame().axes).norm(), 1e-9);
    }
  }
}

TEST(TetraTree, PrincipalFrameFollowsTheLongAxis) {
  const TetraTree tree = TetraTree::build(test::longBone());
  EXPECT_GT(std::abs(tree.frame().axes.col(0).z()), 0.99);  // the bone runs along z
  EXPECT_NEAR(tree.frame().axes.determinant(), 1.0, 1e-12);
}

TEST(TetraTree, PickingMatchesBruteForce) {
  const PointCloud cloud = test::longBone();
  const TetraTree tree = TetraTree::build(cloud, adaptive(200));
  const std::vector<NodeId> leaves = tree.leaves();
  std::mt19937 rng(5);
  for (int i = 0; i < 20000; ++i) {
    const Vec3 w = test::randomDirection(rng);
    const Vec3 d = tree.frame().toLocalDirection(w);
    std::vector<NodeId> found;
    for (const NodeId leaf : leaves) {
      if (tree.node(leaf).cone.contains(d)) found.push_back(leaf);
    }
    ASSERT_EQ(found.size(), 1u);
    ASSERT_EQ(tree.leafForDirection(w), found[0]);
  }
  for (PointId p = 0; p < cloud.size(); ++p)
    ASSERT_EQ(tree.leafAt(cloud[p].position), tree.leafOf(p));
}

TEST(TetraTree, PathsRunFromRootToLeaf) {
  const PointCloud cloud = test::longBone();
  const TetraTree tree = TetraTree::build(cloud, adaptive(200));
  for (PointId p = 0; p < cloud.size(); p += 7) {
    const std::vector<NodeId> path = tree.pathTo(p);
    ASSERT_EQ(path.front(), kRootNode);
    ASSERT_EQ(path.back(), tree.leafOf(p));
    for (std::size_t i = 1; i < path.size(); ++i) {
      ASSERT_EQ(tree.node(path[i]).parent, path[i - 1]);
      ASSERT_EQ(tree.node(path[i]).level, static_cast<int>(i));
    }
  }
}

TEST(TetraTree, LevelCutsPartitionSpaceAndPoints) {
  const PointCloud cloud = test::longBone();
  const TetraTree tree = TetraTree::build(cloud, adaptive(200));
  ASSERT_GE(tree.depth(), 4);
  EXPECT_EQ(tree.levelCut(0), std::vector<NodeId>{kRootNode});
  for (int level = 1; level <= tree.depth() + 1; ++level) {
    const std::vector<NodeId> cut = tree.levelCut(level);
    std::size_t points = 0;
    double solidAngle = 0.0;
    std::set<NodeId> inCut(cut.begin(), cut.end());
    for (const NodeId id : cut) {
      const TetraNode& n = tree.node(id);
      EXPECT_TRUE(n.level == level || (n.isLeaf() && n.level < level));
      points += n.pointCount();
      solidAngle += n.cone.solidAngle();
    }
    EXPECT_EQ(points, cloud.size());
    EXPECT_NEAR(solidAngle, 4 * std::numbers::pi, 1e-9);
    for (PointId p = 0; p < cloud.size(); p += 13) {
      int hits = 0;
      for (const NodeId id : tree.pathTo(p)) hits += inCut.count(id) ? 1 : 0;
      ASSERT_EQ(hits, 1);
    }
  }
  EXPECT_EQ(tree.levelCut(tree.depth()), tree.leaves());
}

TEST(TetraTree, TraversalsVisitEveryNodeOnceInOrder) {
  const TetraTree tree = TetraTree::build(test::longBone(), adaptive(200));
  const std::size_t n = tree.nodes().size();
  const std::vector<NodeId> post = tree.postOrder();
  ASSERT_EQ(post.size(), n);
  EXPECT_EQ(post.back(), kRootNode);
  std::vector<int> position(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(position[post[i]], -1);
    position[post[i]] = static_cast<int>(i);
  }
  for (NodeId id = 1; id < n; ++id) {
    EXPECT_LT(position[id], position[tree.node(id).parent]);
    if (tree.node(id).childIndex > 0) {
      EXPECT_LT(position[id - 1], position[id]);
    }  // sibling order
  }
  const std::vector<NodeId> levels = tree.levelOrder();
  ASSERT_EQ(levels.size(), n);
  for (std::size_t i = 1; i < n; ++i) {
    EXPECT_LE(tree.node(levels[i - 1]).level, tree.node(levels[i]).level);
  }
}

TEST(TetraTree, SameLevelNeighboursShareAFace) {
  const TetraTree tree = TetraTree::build(test::randomCloud(100000, 6), adaptive(0, 4));
  ASSERT_EQ(tree.nodes().size(), 681u);  // complete to level 4
  for (NodeId id = 1; id < tree.nodes().size(); ++id) {
    const TetraNode& node = tree.node(id);
    const std::array<NodeId, 3> across = tree.faceNeighbours(id);
    EXPECT_EQ(std::set<NodeId>(across.begin(), across.end()).size(), 3u);
    for (int f = 0; f < 3; ++f) {
      const TetraNode& other = tree.node(across[f]);
      ASSERT_NE(across[f], id);
      ASSERT_EQ(other.level, node.level);
      // The two vertices of face f are vertices of the neighbour, exactly (integer vectors).
      int shared = 0;
      for (const int v : {(f + 1) % 3, (f + 2) % 3}) {
        for (int w = 0; w < 3; ++w) shared += other.cone.vertex(w) == node.cone.vertex(v) ? 1 : 0;
      }
      EXPECT_EQ(shared, 2);
      // And it sees this cone across the same plane.
      int back = 0;
      for (int g = 0; g < 3; ++g) {
        if (other.cone.faceNormal(g) == node.cone.faceNormal(f)) {
          EXPECT_EQ(tree.faceNeighbour(across[f], g), id);
          EXPECT_EQ(other.cone.faceInside(g), -node.cone.faceInside(f));
          ++back;
        }
      }
      EXPECT_EQ(back, 1);
    }
  }
  for (const NodeId leaf : tree.leaves()) EXPECT_EQ(tree.leafNeighbours(leaf).size(), 3u);
}

TEST(TetraTree, LeafAdjacencyIsSymmetricOnAnAdaptiveTree) {
  const TetraTree tree = TetraTree::build(test::longBone(), adaptive(150));
  const std::vector<NodeId> leaves = tree.leaves();
  std::size_t finer = 0;
  for (const NodeId leaf : leaves) {
    const std::vector<NodeId> around = tree.leafNeighbours(leaf);
    EXPECT_GE(around.size(), 3u);
    finer += around.size() > 3 ? 1 : 0;
    for (const NodeId other : around) {
      ASSERT_TRUE(tree.node(other).isLeaf());
      ASSERT_NE(other, leaf);
      const std::vector<NodeId> back = tree.leafNeighbours(other);
      EXPECT_TRUE(std::binary_search(back.begin(), back.end(), leaf));
    }
  }
  EXPECT_GT(finer, 0u);  // some leaves border finer ones: the adaptive case was exercised
}

TEST(TetraTree, RevisionCountsEveryChange) {
  const PointCloud bone = test::longBone();
  TetraTree tree = TetraTree::build(bone, adaptive(500));
  EXPECT_EQ(tree.revision(), 1u);
  tree.setOptions(adaptive(500));
  EXPECT_EQ(tree.revision(), 1u);  // nothing changed
  const std::size_t before = tree.leaves().size();
  tree.setOptions(adaptive(100));
  EXPECT_EQ(tree.revision(), 2u);
  EXPECT_GT(tree.leaves().size(), before);
  expectTreeInvariants(tree, bone);

  const PointCloud circles = test::ellipseStack(10, 5, 5, 30);
  tree.setPoints(circles);
  EXPECT_EQ(tree.revision(), 3u);
  EXPECT_EQ(tree.pointCount(), circles.size());
  expectTreeInvariants(tree, circles);

  TetraTreeOptions bad;
  bad.maxDepth = 0;
  EXPECT_THROW(tree.setOptions(bad), InputError);
  bad.maxDepth = 14;
  EXPECT_THROW(tree.setOptions(bad), InputError);
  EXPECT_THROW(TetraTree::build(circles, bad), InputError);
  EXPECT_EQ(tree.revision(), 3u);
  EXPECT_EQ(tree.options(), adaptive(100));
}

TEST(TetraTree, DeepestAllowedTreeStaysExact) {
  const PointCloud cloud = test::randomCloud(30000, 8);
  const TetraTree tree = TetraTree::build(cloud, adaptive(1, 13));
  EXPECT_EQ(tree.depth(), 13);
  EXPECT_TRUE(test::partitionHolds(tree, cloud, 1e7));  // brute force on a sample: ~30k leaves
  EXPECT_TRUE(test::envelopesHold(tree, cloud));
  EXPECT_TRUE(test::solidAnglesAddUp(tree));
}

TEST(TetraTree, EnvelopeCornersLieOnTheCoverPlane) {
  const TetraTree tree = TetraTree::build(test::longBone(), adaptive(300));
  for (NodeId id = 1; id < tree.nodes().size(); ++id) {
    const EnvelopingTetrahedron& t = tree.node(id).envelope;
    const auto plane = t.coverPlane();
    for (const Vec3& c : t.corners) EXPECT_NEAR(plane.signedDistance(c), 0.0, 1e-9);
    EXPECT_NEAR(plane.signedDistance(t.apex), -t.height, 1e-9);
    EXPECT_NEAR(t.axis.norm(), 1.0, 1e-12);
  }
}

}  // namespace
}  // namespace fm
