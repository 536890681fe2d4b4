#include "core/phantom/SceneLayout.h"

#include "core/geometry/Error.h"
#include "core/phantom/Random.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fm {
namespace {

constexpr double kNaturalLongBoneMm = 260.0;
constexpr double kNaturalRadiusMm = 180.0;  ///< length of the touching kind's forearm bone

/// A rigid motion of a fragment away from its place in the intact bone (scaled bone frame, mm).
struct Displacement {
  Vec3 translationMm = Vec3::Zero();
  Vec3 axis = Vec3::UnitX();  ///< rotation axis through the fracture's point
  double angleDeg = 0.0;
  int pivotFracture = -1;  ///< whose point the rotation turns about; -1: no rotation
};

struct FragmentPlan {
  std::string name;
  std::vector<PieceSide> keep;
  Displacement displacement;
};

struct BonePlan {
  std::shared_ptr<const BoneShape> shape;
  Vec3 centre = Vec3::Zero();  ///< natural mm: where the bone frame's origin sits in the scene
  bool elongated = false;      ///< its length was chosen to fill the grid's z extent
  std::vector<FractureSurface> fractures;  ///< gap terms are filled in by fit()
  std::vector<FragmentPlan> fragments;
};

/// What a plan builder needs to know: the long bones' natural length and the world gap.
struct PlanContext {
  double longBoneMm = kNaturalLongBoneMm;
  double gapMm = 3.0;  ///< world mm
  double scale = 1.0;  ///< world mm per natural mm (for the hinge slope)
  std::uint64_t seed = 1;
};

FractureSurface fracture(const Vec3& point, const Vec3& normal, std::uint64_t seed, double gapMm) {
  FractureSurface f;
  f.point = point;
  f.normal = normal.normalized();
  f.seed = seed;
  f.gapMm = gapMm;
  f.prepare();
  return f;
}

/// A unit vector in the fracture plane, for lateral shifts and hinge axes.
Vec3 inPlane(const Vec3& normal, const Vec3& hint) {
  return (hint - hint.dot(normal) * normal).normalized();
}

/// Moves a fragment off its fracture: outward along the normal (so the gap only widens), a
/// lateral shift, and a small tilt.
Displacement displaced(const FractureSurface& f, int fracture, int side, const Vec3& lateralHint) {
  const Vec3 outward = side * f.normal;
  Displacement d;
  d.translationMm = 1.0 * outward + 1.5 * inPlane(f.normal, lateralHint);
  d.axis = inPlane(f.normal, lateralHint.cross(f.normal));
  d.angleDeg = 2.0 * side;
  d.pivotFracture = fracture;
  return d;
}

BonePlan patellaPlan() {
  BonePlan b;
  b.shape = std::make_shared<PatellaShape>();
  b.fragments.push_back({"patella", {}, {}});
  return b;
}

BonePlan condylePlan() {
  BonePlan b;
  b.shape = std::make_shared<CondyleShape>();
  b.fragments.push_back({"femur-distal", {}, {}});
  return b;
}

/// A tibia along z broken into `pieces` (2 or 3) displaced fragments by oblique fractures
/// through the plain shaft.
BonePlan brokenTibiaPlan(const PlanContext& c, int pieces, const std::string& prefix) {
  LongBoneParams params;
  params.lengthMm = c.longBoneMm;
  auto shape = std::make_shared<LongBoneShape>(params);
  BonePlan b;
  b.shape = shape;
  b.elongated = true;
  // An oblique plane rises by about 0.4 shaft radii across the shaft; keep that inside too.
  const double tilt = 0.4 * params.shaftRadiusMm;
  auto [low, high] = shape->plainShaft();
  low += tilt;
  high -= tilt;
  const double mid = 0.5 * (low + high), half = std::max(0.5 * (high - low), 2.0 * tilt);
  if (pieces == 2) {
    b.fractures.push_back(
        fracture({0, 0, mid + 0.1 * half}, {0.4, 0.2, 1}, mixSeed(c.seed, 11), c.gapMm));
    b.fragments.push_back({prefix + "-distal", {{0, -1}}, {}});
    b.fragments.push_back(
        {prefix + "-proximal", {{0, 1}}, displaced(b.fractures[0], 0, 1, Vec3::UnitX())});
    return b;
  }
  b.fractures.push_back(
      fracture({0, 0, mid - 0.6 * half}, {-0.3, 0.25, 1}, mixSeed(c.seed, 12), c.gapMm));
  b.fractures.push_back(
      fracture({0, 0, mid + 0.7 * half}, {0.35, 0.15, 1}, mixSeed(c.seed, 13), c.gapMm));
  b.fragments.push_back(
      {prefix + "-distal", {{0, -1}}, displaced(b.fractures[0], 0, -1, Vec3::UnitY())});
  b.fragments.push_back({prefix + "-shaft", {{0, 1}, {1, -1}}, {}});
  b.fragments.push_back(
      {prefix + "-proximal", {{1, 1}}, displaced(b.fractures[1], 1, 1, Vec3::UnitX())});
  return b;
}

/// A forearm bone broken through its distal metaphysis; the fragments stay in contact over the
/// half of the fracture where a hinge gap has not opened.
BonePlan touchingPlan(const PlanContext& c) {
  LongBoneParams params;
  params.lengthMm = std::min(c.longBoneMm, kNaturalRadiusMm);
  params.shaftRadiusMm = 10.0;
  params.canalRadiusMm = 5.5;
  params.bowMm = 2.0;
  params.proximalRadiiMm = {15.0, 14.0, 13.0};
  params.distalRadiiMm = {22.0, 16.0, 15.0};
  BonePlan b;
  b.shape = std::make_shared<LongBoneShape>(params);
  b.elongated = true;
  const double z = -0.5 * params.lengthMm + 1.4 * params.distalRadiiMm.z();
  FractureSurface f = fracture({0, 0, z}, {0.25, -0.2, 1}, mixSeed(c.seed, 21), 0.0);
  f.hingeAxis = inPlane(f.normal, Vec3::UnitX());
  // Opens to the full gap at the bone's far side, from zero at the fracture's centre line.
  f.hingeSlope = 0.5 * c.gapMm / (c.scale * params.distalRadiiMm.x());
  b.fractures.push_back(f);
  b.fragments.push_back({"radius-distal", {{0, -1}}, {}});
  b.fragments.push_back({"radius-proximal", {{0, 1}}, {}});
  return b;
}

std::vector<BonePlan> plan(PhantomKind kind, const PlanContext& c, int longBonePieces) {
  switch (kind) {
    case PhantomKind::Patella:
      return {patellaPlan()};
    case PhantomKind::Condyle:
      return {condylePlan()};
    case PhantomKind::LongBone:
      return {brokenTibiaPlan(c, longBonePieces, "tibia")};
    case PhantomKind::Touching:
      return {touchingPlan(c)};
    case PhantomKind::Mixed: {
      // Side by side in the axial plane, >= 12 mm apart at natural size; the patella anterior.
      BonePlan tibia = brokenTibiaPlan(c, 2, "tibia");
      tibia.centre = {-52, 0, 0};
      BonePlan femur = condylePlan();
      femur.centre = {22, 0, -25};
      BonePlan patella = patellaPlan();
      patella.centre = {-10, -50, -20};
      std::vector<BonePlan> plans;
      plans.push_back(std::move(patella));
      plans.push_back(std::move(tibia));
      plans.push_back(std::move(femur));
      return plans;
    }
  }
  return {};
}

Box3 planBounds(const std::vector<BonePlan>& plans, bool rigidOnly) {
  Box3 box;
  for (const BonePlan& b : plans) {
    if (rigidOnly && b.elongated) continue;
    const Box3 own = b.shape->bounds();
    box.extend(Box3(own.min() + b.centre, own.max() + b.centre));
  }
  return box;
}

Eigen::Isometry3d toIsometry(const Displacement& d, const BonePlan& b, double scale) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.translate(d.translationMm);
  if (d.pivotFracture >= 0) {
    const Vec3 pivot = scale * b.fractures[d.pivotFracture].point;
    m.translate(pivot);
    m.rotate(Eigen::AngleAxisd(d.angleDeg * std::numbers::pi / 180.0, d.axis));
    m.translate(-pivot);
  }
  return m;
}

}  // namespace

Scene buildScene(const PhantomOptions& options) {
  if (options.longBoneFragments != 2 && options.longBoneFragments != 3)
    throw InputError("longBoneFragments must be 2 or 3, got " +
                     std::to_string(options.longBoneFragments));
  const Vec3 extent(options.size[0] * options.spacingMm.x(),
                    options.size[1] * options.spacingMm.y(),
                    options.size[2] * options.spacingMm.z());
  Scene scene;
  scene.bodySemiAxesMm = 0.45 * extent.head<2>();
  // Bones fit in the box inscribed in the body ellipse (half-axes / sqrt 2), with soft tissue
  // around them, and clear of the first and last slices so every fragment's caps are inside.
  const Vec2 usableXy = (0.68 * scene.bodySemiAxesMm).array() - 1.0;
  const double usableZ = 0.5 * extent.z() - std::max(2.0 * options.spacingMm.z(), 3.0);

  PlanContext context;
  context.seed = options.seed;
  context.gapMm = std::max(options.fractureGapMm, 2.0 * options.spacingMm.maxCoeff());
  std::vector<BonePlan> plans = plan(options.kind, context, options.longBoneFragments);

  const Box3 all = planBounds(plans, false);
  const Box3 rigid = planBounds(plans, true);
  double scale = 1.0;
  for (int a = 0; a < 2; ++a) scale = std::min(scale, usableXy[a] / (0.5 * all.sizes()[a]));
  if (!rigid.isEmpty()) scale = std::min(scale, usableZ / (0.5 * rigid.sizes().z()));
  scale = std::max(scale, 1e-3);

  context.scale = scale;
  context.longBoneMm = std::min(kNaturalLongBoneMm, 2.0 * usableZ / scale - 4.0);
  plans = plan(options.kind, context, options.longBoneFragments);
  const Vec3 centre = planBounds(plans, false).center();

  scene.cortexMm = options.cortexMm * std::clamp(scale, 0.5, 1.0);
  int label = 1;
  for (BonePlan& b : plans) {
    SceneBone bone;
    bone.shape = b.shape;
    bone.scale = scale;
    bone.fractures = b.fractures;
    scene.bones.push_back(bone);
    const Eigen::Translation3d place(scale * (b.centre - centre));
    for (const FragmentPlan& fp : b.fragments) {
      SceneFragment f;
      f.label = label++;
      f.name = fp.name;
      f.bone = static_cast<int>(scene.bones.size()) - 1;
      f.keep = fp.keep;
      f.toWorld = place * toIsometry(fp.displacement, b, scale);
      scene.fragments.push_back(f);
    }
  }
  measureFragments(scene, options.volumeSamples);
  return scene;
}

}  // namespace fm
