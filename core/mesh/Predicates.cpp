#include "core/mesh/Predicates.h"

#include <cmath>
#include <limits>
#include <vector>

namespace fm {
namespace {

// Floating-point expansions (Shewchuk 1997): a value is held exactly as a sum of non-overlapping
// doubles in increasing magnitude; its sign is the sign of the last (largest) component.
using Expansion = std::vector<double>;

constexpr double kEpsilon = std::numeric_limits<double>::epsilon() / 2;  // 2^-53
constexpr double kOrient3dBound = (7.0 + 56.0 * kEpsilon) * kEpsilon;
constexpr double kOrient2dBound = (3.0 + 16.0 * kEpsilon) * kEpsilon;

void twoSum(double a, double b, double& x, double& y) {
  x = a + b;
  const double bv = x - a;
  const double av = x - bv;
  y = (a - av) + (b - bv);
}

// The exact value a*b = x + y; fma makes the error term exact without Dekker's splitting.
void twoProduct(double a, double b, double& x, double& y) {
  x = a * b;
  y = std::fma(a, b, -x);
}

Expansion grow(const Expansion& e, double b) {
  Expansion h;
  h.reserve(e.size() + 1);
  double q = b;
  for (double ei : e) {
    double sum = 0, err = 0;
    twoSum(q, ei, sum, err);
    if (err != 0) h.push_back(err);
    q = sum;
  }
  if (q != 0 || h.empty()) h.push_back(q);
  return h;
}

Expansion add(Expansion e, const Expansion& f) {
  for (double fi : f) e = grow(e, fi);
  return e;
}

Expansion negate(Expansion e) {
  for (double& x : e) x = -x;
  return e;
}

Expansion scale(const Expansion& e, double b) {
  Expansion h{0.0};
  for (double ei : e) {
    double x = 0, y = 0;
    twoProduct(ei, b, x, y);
    h = grow(grow(h, y), x);
  }
  return h;
}

Expansion multiply(const Expansion& e, const Expansion& f) {
  Expansion h{0.0};
  for (double fi : f) h = add(h, scale(e, fi));
  return h;
}

Expansion difference(double a, double b) {
  double x = 0, y = 0;
  twoSum(a, -b, x, y);
  return grow(Expansion{y}, x);
}

int sign(const Expansion& e) {
  for (auto it = e.rbegin(); it != e.rend(); ++it) {
    if (*it > 0) return 1;
    if (*it < 0) return -1;
  }
  return 0;
}

int sign(double v) {
  return (v > 0) - (v < 0);
}

// det [a - d; b - d; c - d], exactly.
int orient3dExact(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Expansion adx = difference(a.x(), d.x()), ady = difference(a.y(), d.y()),
                  adz = difference(a.z(), d.z());
  const Expansion bdx = difference(b.x(), d.x()), bdy = difference(b.y(), d.y()),
                  bdz = difference(b.z(), d.z());
  const Expansion cdx = difference(c.x(), d.x()), cdy = difference(c.y(), d.y()),
                  cdz = difference(c.z(), d.z());
  const Expansion m1 = add(multiply(bdx, cdy), negate(multiply(cdx, bdy)));
  const Expansion m2 = add(multiply(cdx, ady), negate(multiply(adx, cdy)));
  const Expansion m3 = add(multiply(adx, bdy), negate(multiply(bdx, ady)));
  return sign(add(add(multiply(adz, m1), multiply(bdz, m2)), multiply(cdz, m3)));
}

// Shewchuk's orient3d: det [a - d; b - d; c - d], positive when d is below the plane of the
// counter-clockwise (a, b, c).
int shewchukOrient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const double adx = a.x() - d.x(), bdx = b.x() - d.x(), cdx = c.x() - d.x();
  const double ady = a.y() - d.y(), bdy = b.y() - d.y(), cdy = c.y() - d.y();
  const double adz = a.z() - d.z(), bdz = b.z() - d.z(), cdz = c.z() - d.z();
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
  const double permanent = (std::abs(bdxcdy) + std::abs(cdxbdy)) * std::abs(adz) +
                           (std::abs(cdxady) + std::abs(adxcdy)) * std::abs(bdz) +
                           (std::abs(adxbdy) + std::abs(bdxady)) * std::abs(cdz);
  if (std::abs(det) > kOrient3dBound * permanent) return sign(det);
  return orient3dExact(a, b, c, d);
}

}  // namespace

int orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  // det [b - a; c - a; d - a] = ((b - a) x (c - a)) . (d - a).
  return shewchukOrient3d(b, c, d, a);
}

int orient2d(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double left = (a.x() - c.x()) * (b.y() - c.y());
  const double right = (a.y() - c.y()) * (b.x() - c.x());
  const double det = left - right;
  if (std::abs(det) > kOrient2dBound * (std::abs(left) + std::abs(right))) return sign(det);
  const Expansion exact = add(multiply(difference(a.x(), c.x()), difference(b.y(), c.y())),
                              negate(multiply(difference(a.y(), c.y()), difference(b.x(), c.x()))));
  return sign(exact);
}

int orient2dProjected(const Vec3& a, const Vec3& b, const Vec3& c, int axis) {
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  return orient2d({a[u], a[v]}, {b[u], b[v]}, {c[u], c[v]});
}

bool collinear(const Vec3& a, const Vec3& b, const Vec3& c) {
  return orient2dProjected(a, b, c, 0) == 0 && orient2dProjected(a, b, c, 1) == 0 &&
         orient2dProjected(a, b, c, 2) == 0;
}

}  // namespace fm
