#include "core/tetratree/TetraCone.h"

#include "core/tetratree/ExactSign.h"

#include <Eigen/Geometry>

#include <cassert>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <numeric>

namespace fm {

namespace {

std::int64_t toInt(double x) {
  return static_cast<std::int64_t>(std::llround(x));
}

/// The plane through the origin, a and b as its one canonical normal: a x b divided by the gcd
/// of its components, first nonzero component positive. Exact: the inputs are small integers.
Vec3 canonicalNormal(const Vec3& a, const Vec3& b) {
  const std::int64_t ax = toInt(a.x()), ay = toInt(a.y()), az = toInt(a.z());
  const std::int64_t bx = toInt(b.x()), by = toInt(b.y()), bz = toInt(b.z());
  std::int64_t n[3] = {ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx};
  const std::int64_t g = std::gcd(std::gcd(std::abs(n[0]), std::abs(n[1])), std::abs(n[2]));
  assert(g > 0 && "cone with collinear vertices");
  const std::int64_t first = n[0] != 0 ? n[0] : (n[1] != 0 ? n[1] : n[2]);
  const std::int64_t s = first > 0 ? g : -g;
  return Vec3(static_cast<double>(n[0] / s), static_cast<double>(n[1] / s),
              static_cast<double>(n[2] / s));
}

}  // namespace

int planeSide(const Vec3& n, const Vec3& d) {
  const int s = exactDotSign(n, d);
  return s != 0 ? s : 1;  // canonical normals point towards the perturbation (eps, eps^2, eps^3)
}

double solidAngle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double la = a.norm(), lb = b.norm(), lc = c.norm();
  const double numerator = std::abs(a.dot(b.cross(c)));
  const double denominator = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
  return 2.0 * std::atan2(numerator, denominator);
}

TetraCone::TetraCone(const Vec3& v1, const Vec3& v2, const Vec3& v3) : v_{v1, v2, v3} {
  for (int i = 0; i < 3; ++i) {
    n_[i] = canonicalNormal(v_[(i + 1) % 3], v_[(i + 2) % 3]);
    inside_[i] = exactDotSign(n_[i], v_[i]);
    assert(inside_[i] != 0);
  }
}

std::array<TetraCone, 8> TetraCone::octants() {
  std::array<TetraCone, 8> cones;
  for (int k = 0; k < 8; ++k) {
    const double sx = (k & 1) ? -kScale : kScale;
    const double sy = (k & 2) ? -kScale : kScale;
    const double sz = (k & 4) ? -kScale : kScale;
    cones[k] = TetraCone(Vec3(sx, 0, 0), Vec3(0, sy, 0), Vec3(0, 0, sz));
  }
  return cones;
}

std::array<TetraCone, 4> TetraCone::children() const {
  // Midpoints stay integers for kMaxSubdivisions levels: coordinates are multiples of
  // kScale / 2^level.
  const Vec3 m12 = 0.5 * (v_[0] + v_[1]);
  const Vec3 m23 = 0.5 * (v_[1] + v_[2]);
  const Vec3 m31 = 0.5 * (v_[2] + v_[0]);
  assert(m12.array().round().matrix() == m12 && m23.array().round().matrix() == m23 &&
         m31.array().round().matrix() == m31 && "subdivided beyond kMaxSubdivisions");
  return {TetraCone(v_[0], m12, m31), TetraCone(m12, v_[1], m23), TetraCone(m31, m23, v_[2]),
          TetraCone(m12, m23, m31)};
}

bool TetraCone::faceContains(int i, const Vec3& d) const {
  return planeSide(n_[i], d) == inside_[i];
}

Vec3 TetraCone::axis() const {
  const Vec3 u1 = unitVertex(0), u2 = unitVertex(1), u3 = unitVertex(2);
  const double a = (u2 - u3).norm(), b = (u3 - u1).norm(), c = (u1 - u2).norm();
  return (a * u1 + b * u2 + c * u3).normalized();
}

double TetraCone::solidAngle() const {
  return fm::solidAngle(v_[0], v_[1], v_[2]);
}

}  // namespace fm
