#pragma once
/// @file Sdf.h
/// Signed-distance primitives and operators (mm; negative inside, zero on the surface) from which
/// the bone shapes are built. The ellipsoid is a first-order estimate (exact on the surface, close
/// near it), which is what the cortical shell and the partial-volume test need; everything else is
/// exact or a lower bound of the true distance.
#include "core/geometry/Contours.h"

#include <algorithm>
#include <cmath>

namespace fm::sdf {

/// Sphere of radius r (mm) centred at the origin.
inline double sphere(const Vec3& p, double r) {
  return p.norm() - r;
}

/// Axis-aligned ellipsoid with semi-axes radii (mm) centred at the origin: f / |grad f| of the
/// normalised implicit function, so the shell thickness is close to uniform near the surface.
inline double ellipsoid(const Vec3& p, const Vec3& radii) {
  const double k0 = p.cwiseQuotient(radii).norm();
  const double k1 = p.cwiseQuotient(radii.cwiseProduct(radii)).norm();
  if (k1 == 0.0) return -radii.minCoeff();
  return k0 * (k0 - 1.0) / k1;
}

/// Cylinder of radius r (mm) along z, capped flat at zMin and zMax (mm).
inline double cappedCylinderZ(const Vec3& p, double r, double zMin, double zMax) {
  const double dr = std::sqrt(p.x() * p.x() + p.y() * p.y()) - r;
  const double dz = std::max(zMin - p.z(), p.z() - zMax);
  const double er = std::max(dr, 0.0), ez = std::max(dz, 0.0);
  return std::min(std::max(dr, dz), 0.0) + std::sqrt(er * er + ez * ez);
}

/// Capsule: all points within r (mm) of the segment [a, b].
inline double capsule(const Vec3& p, const Vec3& a, const Vec3& b, double r) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - a - t * ab).norm() - r;
}

/// Union blended over a width k (mm): joins a shaft to its flared end without a crease.
inline double smoothUnion(double a, double b, double k) {
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - 0.25 * k * h * h;
}

/// Intersection blended over a width k (mm).
inline double smoothIntersect(double a, double b, double k) {
  return -smoothUnion(-a, -b, k);
}

/// a minus b, the cut edge rounded over a width k (mm): carves a notch with a rounded floor.
inline double smoothSubtract(double a, double b, double k) {
  return smoothIntersect(a, -b, k);
}

}  // namespace fm::sdf
