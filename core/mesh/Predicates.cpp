#include "core/mesh/Predicates.h"

#include <cassert>
#include <cmath>
#include <limits>

namespace fm {
namespace {

// Floating-point expansions (Shewchuk 1997): a value is held exactly as a sum of non-overlapping
// doubles in increasing magnitude; its sign is the sign of the last (largest) component. Fixed
// capacity on the stack: the exact path runs for every coplanar pair of a flat cap, so it must
// not allocate. 196 terms bound the 3x3 determinant of two-term differences.
struct Expansion {
  static constexpr int kCapacity = 196;
  double v[kCapacity];  // only v[0, n) is ever read
  int n = 0;
};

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

// e += b. In place is safe: the k-th output term depends only on input terms 0..k.
void grow(Expansion& e, double b) {
  double q = b;
  int k = 0;
  for (int i = 0; i < e.n; ++i) {
    double sum = 0, err = 0;
    twoSum(q, e.v[i], sum, err);
    if (err != 0) e.v[k++] = err;
    q = sum;
  }
  if (q != 0 || k == 0) e.v[k++] = q;
  assert(k <= Expansion::kCapacity);
  e.n = k;
}

// h += f
void addTo(Expansion& h, const Expansion& f) {
  for (int i = 0; i < f.n; ++i) grow(h, f.v[i]);
}

void negate(Expansion& e) {
  for (int i = 0; i < e.n; ++i) e.v[i] = -e.v[i];
}

// h = e * b
void scale(const Expansion& e, double b, Expansion& h) {
  h.n = 0;
  for (int i = 0; i < e.n; ++i) {
    double x = 0, y = 0;
    twoProduct(e.v[i], b, x, y);
    grow(h, y);
    grow(h, x);
  }
  if (h.n == 0) grow(h, 0.0);
}

// h = e * f
void multiply(const Expansion& e, const Expansion& f, Expansion& h) {
  h.n = 0;
  Expansion partial;
  for (int i = 0; i < f.n; ++i) {
    scale(e, f.v[i], partial);
    addTo(h, partial);
  }
  if (h.n == 0) grow(h, 0.0);
}

// h = a - b
void difference(double a, double b, Expansion& h) {
  double x = 0, y = 0;
  twoSum(a, -b, x, y);
  h.n = 0;
  grow(h, y);
  grow(h, x);
}

// h = e * f - g * k
void crossTerm(const Expansion& e, const Expansion& f, const Expansion& g, const Expansion& k,
               Expansion& h) {
  Expansion right;
  multiply(e, f, h);
  multiply(g, k, right);
  negate(right);
  addTo(h, right);
}

int sign(const Expansion& e) {
  for (int i = e.n - 1; i >= 0; --i) {
    if (e.v[i] > 0) return 1;
    if (e.v[i] < 0) return -1;
  }
  return 0;
}

int sign(double v) {
  return (v > 0) - (v < 0);
}

// det [a - d; b - d; c - d], exactly.
int orient3dExact(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  // Four points on one axis plane (one slice of an axis-aligned scan) give a zero column.
  for (int k = 0; k < 3; ++k) {
    if (a[k] == d[k] && b[k] == d[k] && c[k] == d[k]) return 0;
  }
  Expansion adx, ady, adz, bdx, bdy, bdz, cdx, cdy, cdz;
  difference(a.x(), d.x(), adx);
  difference(a.y(), d.y(), ady);
  difference(a.z(), d.z(), adz);
  difference(b.x(), d.x(), bdx);
  difference(b.y(), d.y(), bdy);
  difference(b.z(), d.z(), bdz);
  difference(c.x(), d.x(), cdx);
  difference(c.y(), d.y(), cdy);
  difference(c.z(), d.z(), cdz);
  Expansion m1, m2, m3;
  crossTerm(bdx, cdy, cdx, bdy, m1);
  crossTerm(cdx, ady, adx, cdy, m2);
  crossTerm(adx, bdy, bdx, ady, m3);
  Expansion det, term;
  multiply(adz, m1, det);
  multiply(bdz, m2, term);
  addTo(det, term);
  multiply(cdz, m3, term);
  addTo(det, term);
  return sign(det);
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
  Expansion acx, acy, bcx, bcy, exact;
  difference(a.x(), c.x(), acx);
  difference(a.y(), c.y(), acy);
  difference(b.x(), c.x(), bcx);
  difference(b.y(), c.y(), bcy);
  crossTerm(acx, bcy, acy, bcx, exact);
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
