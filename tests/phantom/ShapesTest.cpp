#include "core/phantom/Scene.h"
#include "core/phantom/Sdf.h"
#include "core/phantom/Shapes.h"

#include <gtest/gtest.h>

#include <numbers>

namespace fm {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Sdf, EllipsoidIsZeroOnItsSurfaceAndSignedOffIt) {
  const Vec3 r(20, 10, 5);
  for (int i = 0; i < 100; ++i) {
    const double t = 0.13 * i, u = 0.071 * i;
    const Vec3 onSurface(r.x() * std::cos(t) * std::cos(u), r.y() * std::sin(t) * std::cos(u),
                         r.z() * std::sin(u));
    EXPECT_NEAR(sdf::ellipsoid(onSurface, r), 0.0, 1e-9);
    EXPECT_LT(sdf::ellipsoid(0.9 * onSurface, r), 0.0);
    EXPECT_GT(sdf::ellipsoid(1.1 * onSurface, r), 0.0);
  }
  // Close to the true distance along the axes.
  EXPECT_NEAR(sdf::ellipsoid(Vec3(22, 0, 0), r), 2.0, 1e-9);
  EXPECT_NEAR(sdf::ellipsoid(Vec3(0, 0, 4), r), -1.0, 1e-9);
}

TEST(Sdf, CylinderAndSmoothOperators) {
  EXPECT_NEAR(sdf::cappedCylinderZ(Vec3(0, 0, 0), 3, -5, 5), -3.0, 1e-12);
  EXPECT_NEAR(sdf::cappedCylinderZ(Vec3(4, 0, 0), 3, -5, 5), 1.0, 1e-12);
  EXPECT_NEAR(sdf::cappedCylinderZ(Vec3(6, 0, 9), 3, -5, 5), 5.0, 1e-12);
  EXPECT_NEAR(sdf::capsule(Vec3(0, 2, 5), Vec3(0, 0, 0), Vec3(0, 0, 10), 1), 1.0, 1e-12);
  // Far apart, the blends equal the plain operators; close, the union only grows.
  EXPECT_DOUBLE_EQ(sdf::smoothUnion(-1.0, 5.0, 2.0), -1.0);
  EXPECT_LT(sdf::smoothUnion(1.0, 1.0, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(sdf::smoothSubtract(-2.0, -8.0, 2.0), 8.0);
}

/// A sphere of radius r around the origin: the one shape whose pieces have closed-form volumes.
class SphereBone final : public BoneShape {
 public:
  explicit SphereBone(double r) : r_(r) {}
  double distance(const Vec3& q) const override { return sdf::sphere(q, r_); }
  Box3 bounds() const override { return Box3(Vec3::Constant(-r_ - 1), Vec3::Constant(r_ + 1)); }

 private:
  double r_;
};

Scene sphereScene(double r, double scale) {
  Scene scene;
  scene.bones.push_back({std::make_shared<SphereBone>(r), scale, {}});
  SceneFragment f;
  f.label = 1;
  f.toWorld.translate(Vec3(5, -3, 2));
  scene.fragments.push_back(f);
  return scene;
}

TEST(MeasureFragments, SphereVolumeAndBox) {
  Scene scene = sphereScene(10.0, 1.0);
  measureFragments(scene, 1 << 17);
  const double exact = 4.0 / 3.0 * kPi * 1000.0;
  EXPECT_NEAR(scene.fragments[0].volumeMm3 / exact, 1.0, 0.005);
  const Box3& box = scene.fragments[0].worldBounds;
  EXPECT_TRUE(box.contains(Vec3(15, -3, 2) - Vec3(0.01, 0, 0)));
  EXPECT_TRUE(box.contains(Vec3(5, -13, 2) + Vec3(0, 0.01, 0)));
  EXPECT_LT(box.sizes().maxCoeff(), 23.0);
}

TEST(MeasureFragments, ScaleShrinksVolumeCubically) {
  Scene scene = sphereScene(10.0, 0.5);
  measureFragments(scene, 1 << 17);
  EXPECT_NEAR(scene.fragments[0].volumeMm3 / (4.0 / 3.0 * kPi * 125.0), 1.0, 0.005);
}

TEST(MeasureFragments, FlatFractureWithGapLeavesTwoCaps) {
  // A plane fracture (no roughness) at z = 2 with a 3 mm gap: the pieces are spherical caps.
  const double r = 10.0, z0 = 2.0, gap = 3.0;
  Scene scene = sphereScene(r, 1.0);
  FractureSurface f;
  f.point = Vec3(0, 0, z0);
  f.normal = Vec3::UnitZ();
  f.roughnessMm = 0.0;
  f.gapMm = gap;
  f.prepare();
  scene.bones[0].fractures.push_back(f);
  scene.fragments[0].keep = {{0, 1}};
  SceneFragment below = scene.fragments[0];
  below.label = 2;
  below.keep = {{0, -1}};
  scene.fragments.push_back(below);
  measureFragments(scene, 1 << 18);
  const auto cap = [](double radius, double h) { return kPi * h * h * (3 * radius - h) / 3.0; };
  const double above = cap(r, r - (z0 + 0.5 * gap));
  const double under = cap(r, r + (z0 - 0.5 * gap));
  EXPECT_NEAR(scene.fragments[0].volumeMm3 / above, 1.0, 0.01);
  EXPECT_NEAR(scene.fragments[1].volumeMm3 / under, 1.0, 0.01);
}

TEST(Shapes, PatellaHasItsNominalSize) {
  // Measured by bisection along the axes through the widest sections.
  const PatellaShape patella(40, 45, 20);
  const auto extentAlong = [&](const Vec3& from, const Vec3& dir) {
    double lo = 0, hi = 60;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (patella.distance(from + mid * dir) < 0 ? lo : hi) = mid;
    }
    return lo;
  };
  double width = 0;
  for (double z = -20; z <= 20; z += 0.25)
    width = std::max(width, extentAlong(Vec3(0, 0, z), Vec3::UnitX()) +
                                extentAlong(Vec3(0, 0, z), -Vec3::UnitX()));
  EXPECT_NEAR(width, 40.0, 0.5);
  EXPECT_NEAR(extentAlong(Vec3::Zero(), Vec3::UnitZ()) + extentAlong(Vec3::Zero(), -Vec3::UnitZ()),
              45.0, 0.5);
  EXPECT_NEAR(extentAlong(Vec3::Zero(), Vec3::UnitY()) + extentAlong(Vec3::Zero(), -Vec3::UnitY()),
              20.0, 0.5);
  // Triangular: the superior half is wider than the inferior half.
  EXPECT_GT(extentAlong(Vec3(0, 0, 10), Vec3::UnitX()),
            extentAlong(Vec3(0, 0, -10), Vec3::UnitX()) + 3);
}

TEST(Shapes, LongBoneHasACanalInsideItsShaft) {
  const LongBoneShape bone;
  const LongBoneParams& p = bone.params();
  EXPECT_LT(bone.canalDistance(Vec3(0, -p.bowMm, 0)), 0.0);
  EXPECT_LT(bone.distance(Vec3(0, -p.bowMm, 0)), -p.shaftRadiusMm + 0.5);
  EXPECT_GT(bone.distance(Vec3(p.shaftRadiusMm + 1, -p.bowMm, 0)), 0.0);
  // The canal stops short of the ends, which are trabecular.
  EXPECT_GT(bone.canalDistance(Vec3(0, 0, 0.5 * p.lengthMm - 10)), 0.0);
  EXPECT_TRUE(bone.bounds().contains(Vec3(0, 0, 0.5 * p.lengthMm - 0.1)));
}

TEST(Shapes, CondyleNotchIsAConcavity) {
  const CondyleShape femur;
  // Both condyles are bone, the notch between them (posterior, inferior) is not.
  EXPECT_LT(femur.distance(Vec3(19, 10, -20)), 0.0);
  EXPECT_LT(femur.distance(Vec3(-19, 10, -20)), 0.0);
  EXPECT_GT(femur.distance(Vec3(0, 10, -20)), 0.0);
  EXPECT_LT(femur.distance(Vec3(0, 0, 20)), 0.0);  // the metaphysis joins them above
}

}  // namespace
}  // namespace fm
