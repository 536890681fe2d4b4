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

// det [a - d; b - d; c - d], exactly, with floating-point expansions throughout.
int orient3dExpansion(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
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

// The sign of (pu - qu) (rv - sv) - (pv - qv) (ru - su) when every difference and both products
// are exact in floating point (neighbouring lattice coordinates: the common case of a zero
// determinant), which then decides the sign of the rounded difference; 2 when one is not.
int signIfExact(double pu, double qu, double pv, double qv, double ru, double su, double rv,
                double sv) {
  double d[4], e[4];
  twoSum(pu, -qu, d[0], e[0]);
  twoSum(rv, -sv, d[1], e[1]);
  twoSum(pv, -qv, d[2], e[2]);
  twoSum(ru, -su, d[3], e[3]);
  if (e[0] != 0 || e[1] != 0 || e[2] != 0 || e[3] != 0) return 2;
  const double left = d[0] * d[1], right = d[2] * d[3];
  if (std::fma(d[0], d[1], -left) != 0 || std::fma(d[2], d[3], -right) != 0) return 2;
  return sign(left - right);  // exact operands: the rounded difference has the exact sign
}

// Sign of (p - q) x (r - s) in the plane of coordinates (u, v), exactly.
int crossOfDifferences(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s, int u, int v) {
  const double pqu = p[u] - q[u], pqv = p[v] - q[v], rsu = r[u] - s[u], rsv = r[v] - s[v];
  const double left = pqu * rsv, right = pqv * rsu;
  const double det = left - right;
  // Each factor carries one rounding of a difference: a relative error of 3 + O(eps) epsilons
  // per product, as orient2d's bound.
  if (std::abs(det) > kOrient2dBound * (std::abs(left) + std::abs(right))) return sign(det);
  if (const int exact = signIfExact(p[u], q[u], p[v], q[v], r[u], s[u], r[v], s[v]); exact != 2)
    return exact;
  Expansion epu, epv, ersu, ersv, exact;
  difference(p[u], q[u], epu);
  difference(p[v], q[v], epv);
  difference(r[u], s[u], ersu);
  difference(r[v], s[v], ersv);
  crossTerm(epu, ersv, epv, ersu, exact);
  return sign(exact);
}

int orient2dAxes(const Vec3& a, const Vec3& b, const Vec3& c, int u, int v) {
  return orient2d({a[u], a[v]}, {b[u], b[v]}, {c[u], c[v]});
}

// det [a - d; b - d; c - d] when the four points lie on at most two planes normal to axis k
// (two slices of an axis-aligned scan: the case of every slab triangle). Expanding along that
// column, whose entries are 0 or one value h, leaves a 2D determinant over the other two axes:
// an orient2d, or a cross product of two differences. Returns 2 when the points span more than
// two such planes.
int orient3dOnTwoPlanes(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, int k) {
  const double t = d[k];
  const bool ea = a[k] != t, eb = b[k] != t, ec = c[k] != t;
  const int off = ea + eb + ec;
  if (off == 0) return 0;
  // The nonzero entries must be equal: the off-plane points on one second plane.
  const double level = ea ? a[k] : (eb ? b[k] : c[k]);
  if ((ea && a[k] != level) || (eb && b[k] != level) || (ec && c[k] != level)) return 2;
  const int h = level > t ? 1 : -1;  // sign of the column's nonzero entry
  // (u, v, k) is a cyclic order of the axes, so the determinant keeps its sign.
  const int u = (k + 1) % 3, v = (k + 2) % 3;
  if (off == 3) return h * orient2dAxes(a, b, c, u, v);
  if (off == 1) {
    if (ec) return h * orient2dAxes(a, b, d, u, v);
    if (ea) return h * orient2dAxes(b, c, d, u, v);
    return -h * orient2dAxes(a, c, d, u, v);
  }
  if (!ec) return h * crossOfDifferences(b, a, c, d, u, v);
  if (!eb) return h * crossOfDifferences(b, d, c, a, u, v);
  return h * crossOfDifferences(a, d, b, c, u, v);
}

// det [a - d; b - d; c - d], exactly. Slab configurations (the common case: contour points of
// two consecutive slices) reduce to 2D determinants; anything else takes the full expansion.
int orient3dExact(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  for (int k = 2; k >= 0; --k) {  // the slice axis first: k for an axial scan
    const int s = orient3dOnTwoPlanes(a, b, c, d, k);
    if (s != 2) return s;
  }
  return orient3dExpansion(a, b, c, d);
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

namespace detail {
int orient3dFullExpansion(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return orient3dExpansion(b, c, d, a);
}
}  // namespace detail

int orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  // det [b - a; c - a; d - a] = ((b - a) x (c - a)) . (d - a).
  return shewchukOrient3d(b, c, d, a);
}

int orient2d(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double left = (a.x() - c.x()) * (b.y() - c.y());
  const double right = (a.y() - c.y()) * (b.x() - c.x());
  const double det = left - right;
  if (std::abs(det) > kOrient2dBound * (std::abs(left) + std::abs(right))) return sign(det);
  if (const int exact = signIfExact(a.x(), c.x(), a.y(), c.y(), b.x(), c.x(), b.y(), c.y());
      exact != 2)
    return exact;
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
