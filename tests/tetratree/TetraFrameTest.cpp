#include "core/tetratree/TetraFrame.h"

#include "tests/tetratree/SyntheticClouds.h"

#include <gtest/gtest.h>

#include <vector>

namespace fm {
namespace {

std::vector<Vec3> positionsOf(const PointCloud& cloud) {
  std::vector<Vec3> p;
  for (const ContourPoint& c : cloud.points) p.push_back(c.position);
  return p;
}

TEST(TetraFrame, PrincipalAxesPointTowardsTheLongerTail) {
  // Uncorrelated axes, centroid at the origin. x: three at -1, one at +3 (variance 12, tail
  // towards +x); y: three at +0.5, one at -1.5 (variance 3, tail towards -y); z: +-0.1.
  const std::vector<Vec3> points = {
      Vec3(-1, 0, 0),  Vec3(-1, 0, 0),  Vec3(-1, 0, 0),   Vec3(3, 0, 0),   Vec3(0, 0.5, 0),
      Vec3(0, 0.5, 0), Vec3(0, 0.5, 0), Vec3(0, -1.5, 0), Vec3(0, 0, 0.1), Vec3(0, 0, -0.1)};
  const TetraFrame f = principalFrame(points);
  EXPECT_LT(f.apex.norm(), 1e-15);
  EXPECT_LT((f.axes.col(0) - Vec3(1, 0, 0)).norm(), 1e-12);
  EXPECT_LT((f.axes.col(1) - Vec3(0, -1, 0)).norm(), 1e-12);
  EXPECT_LT((f.axes.col(2) - Vec3(0, 0, -1)).norm(), 1e-12);  // right-handed: x cross y
}

TEST(TetraFrame, RotatesWithTheInput) {
  test::LongBoneShape shape;
  shape.jitter = 0.05;
  const PointCloud bone = test::longBone(shape);
  const TetraFrame reference = principalFrame(positionsOf(bone));
  std::mt19937 rng(21);
  for (int r = 0; r < 5; ++r) {
    const Eigen::Matrix3d R = test::randomRotation(rng);
    const Vec3 t(10.0 * r, -3.0, 250.0);
    const TetraFrame f = principalFrame(positionsOf(test::transformed(bone, R, t)));
    EXPECT_LT((f.apex - (R * reference.apex + t)).norm(), 1e-9);
    EXPECT_LT((f.axes - R * reference.axes).norm(), 1e-9);
  }
}

TEST(TetraFrame, ScannerAxesAreTheGridDirections) {
  std::mt19937 rng(2);
  const Eigen::Matrix3d R = test::randomRotation(rng);
  Eigen::Matrix3d leftHanded = R;
  leftHanded.col(2) = -leftHanded.col(2);  // a flipped slice order: kept as given
  const std::vector<Vec3> points = {Vec3(1, 2, 3), Vec3(3, 2, 1)};
  for (const Eigen::Matrix3d& direction : {R, leftHanded}) {
    const TetraFrame f = scannerFrame(points, direction);
    EXPECT_LT((f.axes - direction).norm(), 1e-12);
    EXPECT_EQ(f.apex, Vec3(2, 2, 2));
  }
}

TEST(TetraFrame, LocalCoordinatesRoundTrip) {
  TetraFrame f;
  std::mt19937 rng(4);
  f.axes = test::randomRotation(rng);
  f.apex = Vec3(5, -7, 11);
  const Vec3 p(1.5, 2.5, -3.5);
  EXPECT_LT((f.apex + f.toWorldDirection(f.toLocal(p)) - p).norm(), 1e-12);
  EXPECT_LT((f.toLocalDirection(f.toWorldDirection(p)) - p).norm(), 1e-12);
}

}  // namespace
}  // namespace fm
