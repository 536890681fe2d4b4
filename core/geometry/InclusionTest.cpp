#include "core/geometry/InclusionTest.h"

#include <algorithm>

namespace fm {
namespace {

/// Twice the signed area of (a, b, c); exact for the half-integer grid coordinates of contours.
double orient(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

int sign(double v) {
  return (v > 0) - (v < 0);
}

bool onSegment(const Vec2& a, const Vec2& b, const Vec2& p) {
  return orient(a, b, p) == 0 && std::min(a.x(), b.x()) <= p.x() &&
         p.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= p.y() &&
         p.y() <= std::max(a.y(), b.y());
}

}  // namespace

double signedArea(std::span<const Vec2> polygon) {
  double twice = 0;
  for (std::size_t i = 0, n = polygon.size(); i < n; ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % n];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return twice / 2;
}

Inclusion feitoTorresInclusion(std::span<const Vec2> polygon, const Vec2& p) {
  const std::size_t n = polygon.size();
  if (n < 3) return Inclusion::Outside;
  Vec2 lo = polygon[0], hi = polygon[0];
  for (const Vec2& v : polygon) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  if (p.x() < lo.x() || p.y() < lo.y() || p.x() > hi.x() || p.y() > hi.y())
    return Inclusion::Outside;

  // The origin of the covering triangles sits outside the bounding box, so it is never p.
  const Vec2 origin = lo - Vec2(1, 1);
  int twiceCover = 0;  // in half units: a point on a shared edge O–V_i counts 1/2 per triangle
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % n];
    if (onSegment(a, b, p)) return Inclusion::OnBoundary;
    const int s = sign(orient(origin, a, b));
    if (s == 0) continue;  // a degenerate triangle covers nothing
    const int sa = sign(orient(origin, a, p)) * s;
    const int sb = sign(orient(a, b, p)) * s;
    const int sc = sign(orient(b, origin, p)) * s;
    if (sa < 0 || sb < 0 || sc < 0) continue;
    twiceCover += (sa == 0 || sc == 0) ? s : 2 * s;
  }
  return twiceCover != 0 ? Inclusion::Inside : Inclusion::Outside;
}

bool polygonInside(std::span<const Vec2> inner, std::span<const Vec2> outer) {
  for (const Vec2& v : inner) {
    const Inclusion where = feitoTorresInclusion(outer, v);
    if (where != Inclusion::OnBoundary) return where == Inclusion::Inside;
  }
  return false;  // every vertex on the boundary: the same loop, not a nested one
}

}  // namespace fm
