#include "core/phantom/Shapes.h"

#include "core/phantom/Sdf.h"

#include <algorithm>
#include <cmath>

namespace fm {

// ---- Patella ---------------------------------------------------------------------------------

namespace {
/// Widening of the patella with height: x is divided by this, so the superior half is broader.
constexpr double kPatellaTaper = 0.35;
/// max over t in [-1, 1] of sqrt(1 - t^2) (1 + kPatellaTaper t): how much the taper widens the
/// ellipsoid's widest section, so that widthMm is the shape's true width.
constexpr double kPatellaTaperWidening = 1.0540;
}  // namespace

PatellaShape::PatellaShape(double widthMm, double heightMm, double thicknessMm)
    : rx_(0.5 * widthMm / kPatellaTaperWidening),
      rz_(0.5 * heightMm),
      ryAnterior_(0.6 * thicknessMm),
      ryPosterior_(0.4 * thicknessMm),
      width_(widthMm) {}

double PatellaShape::distance(const Vec3& q) const {
  const double taper = 1.0 + kPatellaTaper * std::clamp(q.z() / rz_, -1.0, 1.0);
  // Posterior face: two flat facets meeting at a median ridge (thicker near x = 0).
  const double ridge = 0.82 + 0.18 * std::exp(-std::pow(q.x() / (0.35 * rx_), 2));
  const double ry = q.y() < 0.0 ? ryAnterior_ : ryPosterior_ * ridge;
  return sdf::ellipsoid(Vec3(q.x() / taper, q.y(), q.z()), Vec3(rx_, ry, rz_));
}

Box3 PatellaShape::bounds() const {
  const double m = 1.0;  // margin for the distance estimate's error near the taper
  return Box3(Vec3(-0.5 * width_ - m, -ryAnterior_ - m, -rz_ - m),
              Vec3(0.5 * width_ + m, ryPosterior_ + m, rz_ + m));
}

// ---- Long bone -------------------------------------------------------------------------------

LongBoneShape::LongBoneShape(const LongBoneParams& params) : p_(params) {
  zProximal_ = 0.5 * p_.lengthMm - p_.proximalRadiiMm.z();
  zDistal_ = -0.5 * p_.lengthMm + p_.distalRadiiMm.z();
  // The canal stops where the ends' trabecular metaphysis begins.
  canalHigh_ = zProximal_ - 0.6 * p_.proximalRadiiMm.z();
  canalLow_ = zDistal_ + 0.6 * p_.distalRadiiMm.z();
}

Vec3 LongBoneShape::unbowed(const Vec3& q) const {
  const double t = std::clamp(2.0 * q.z() / p_.lengthMm, -1.0, 1.0);
  return Vec3(q.x(), q.y() + p_.bowMm * (1.0 - t * t), q.z());
}

double LongBoneShape::distance(const Vec3& q) const {
  const Vec3 u = unbowed(q);
  const double shaft = sdf::cappedCylinderZ(u, p_.shaftRadiusMm, zDistal_, zProximal_);
  const double proximal = sdf::ellipsoid(q - Vec3(0, 0, zProximal_), p_.proximalRadiiMm);
  const double distal = sdf::ellipsoid(q - Vec3(0, 0, zDistal_), p_.distalRadiiMm);
  const double blend = 0.8 * p_.shaftRadiusMm;
  return sdf::smoothUnion(shaft, std::min(proximal, distal), blend);
}

double LongBoneShape::canalDistance(const Vec3& q) const {
  if (canalLow_ > canalHigh_) return std::numeric_limits<double>::infinity();
  return sdf::capsule(unbowed(q), Vec3(0, 0, canalLow_), Vec3(0, 0, canalHigh_), p_.canalRadiusMm);
}

std::pair<double, double> LongBoneShape::plainShaft() const {
  const double blend = 0.8 * p_.shaftRadiusMm;
  return {zDistal_ + p_.distalRadiiMm.z() + blend, zProximal_ - p_.proximalRadiiMm.z() - blend};
}

Box3 LongBoneShape::bounds() const {
  const double rx = std::max({p_.proximalRadiiMm.x(), p_.distalRadiiMm.x(), p_.shaftRadiusMm});
  const double ry = std::max({p_.proximalRadiiMm.y(), p_.distalRadiiMm.y(), p_.shaftRadiusMm});
  const double m = 2.0;  // the smooth union bulges a little beyond its parts
  return Box3(Vec3(-rx - m, -ry - m - p_.bowMm, -0.5 * p_.lengthMm - m),
              Vec3(rx + m, ry + m, 0.5 * p_.lengthMm + m));
}

// ---- Distal femur ----------------------------------------------------------------------------

namespace {
const Vec3 kMetaphysisCentre(0, 0, 8);
const Vec3 kMetaphysisRadii(30, 22, 24);
const Vec3 kLobeRadii(15, 26, 20);
constexpr double kLobeX = 19.0, kLobeY = 4.0, kLobeZ = -12.0;
const Vec3 kTrochleaCentre(0, -12, -4);
const Vec3 kTrochleaRadii(22, 10, 14);
const Vec3 kNotchCentre(0, 16, -20);
const Vec3 kNotchRadii(8, 22, 20);
constexpr double kShaftRadius = 13.0, kShaftBottom = 10.0;
}  // namespace

CondyleShape::CondyleShape(double shaftLengthMm) : shaftTop_(kShaftBottom + shaftLengthMm) {}

double CondyleShape::distance(const Vec3& q) const {
  const double shaft = sdf::cappedCylinderZ(q, kShaftRadius, kShaftBottom - 20.0, shaftTop_);
  const double metaphysis = sdf::ellipsoid(q - kMetaphysisCentre, kMetaphysisRadii);
  const double lateral = sdf::ellipsoid(q - Vec3(kLobeX, kLobeY, kLobeZ), kLobeRadii);
  const double medial = sdf::ellipsoid(q - Vec3(-kLobeX, kLobeY, kLobeZ), kLobeRadii);
  const double trochlea = sdf::ellipsoid(q - kTrochleaCentre, kTrochleaRadii);
  double d = sdf::smoothUnion(shaft, metaphysis, 12.0);
  d = sdf::smoothUnion(d, std::min(lateral, medial), 6.0);
  d = sdf::smoothUnion(d, trochlea, 4.0);
  const double notch = sdf::ellipsoid(q - kNotchCentre, kNotchRadii);
  return sdf::smoothSubtract(d, notch, 3.0);
}

double CondyleShape::canalDistance(const Vec3& q) const {
  const double low = kShaftBottom + 25.0, high = shaftTop_ - 8.0;
  if (low > high) return std::numeric_limits<double>::infinity();
  return sdf::capsule(q, Vec3(0, 0, low), Vec3(0, 0, high), 7.0);
}

Box3 CondyleShape::bounds() const {
  const double m = 2.0;
  return Box3(
      Vec3(-kLobeX - kLobeRadii.x() - m, -kMetaphysisRadii.y() - m, kLobeZ - kLobeRadii.z() - m),
      Vec3(kLobeX + kLobeRadii.x() + m, kLobeY + kLobeRadii.y() + m, shaftTop_ + m));
}

}  // namespace fm
