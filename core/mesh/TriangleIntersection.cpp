#include "core/mesh/TriangleIntersection.h"

#include "core/mesh/Predicates.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cassert>
#include <cmath>

namespace fm {
namespace {

// A plane of projection on which triangle (a, b, c) keeps a non-zero area: for coplanar
// configurations the 2D orientations there have the signs of the 3D ones within the plane.
int projectionAxis(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a);
  int order[3] = {0, 1, 2};
  std::sort(order, order + 3, [&](int i, int j) { return std::abs(n[i]) > std::abs(n[j]); });
  for (int axis : order) {
    if (orient2dProjected(a, b, c, axis) != 0) return axis;
  }
  assert(false && "degenerate triangle");
  return 2;
}

struct Plane2 {
  int axis;
  int o(const Vec3& a, const Vec3& b, const Vec3& c) const {
    return orient2dProjected(a, b, c, axis);
  }
  // For a point known to be collinear with segment pq: whether it lies between p and q.
  bool between(const Vec3& p, const Vec3& q, const Vec3& x) const {
    for (int k = 0; k < 3; ++k) {
      if (k == axis) continue;
      if (x[k] < std::min(p[k], q[k]) || x[k] > std::max(p[k], q[k])) return false;
    }
    return true;
  }
};

bool segmentsIntersect2(const Plane2& pl, const Vec3& p, const Vec3& q, const Vec3& a,
                        const Vec3& b) {
  const int d1 = pl.o(p, q, a), d2 = pl.o(p, q, b), d3 = pl.o(a, b, p), d4 = pl.o(a, b, q);
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && pl.between(p, q, a)) || (d2 == 0 && pl.between(p, q, b)) ||
         (d3 == 0 && pl.between(a, b, p)) || (d4 == 0 && pl.between(a, b, q));
}

bool pointInTriangle2(const Plane2& pl, const Vec3& x, const Vec3& a, const Vec3& b,
                      const Vec3& c) {
  const int s = pl.o(a, b, c);
  return pl.o(a, b, x) * s >= 0 && pl.o(b, c, x) * s >= 0 && pl.o(c, a, x) * s >= 0;
}

// Closed segment pq against closed triangle abc in a plane.
bool segmentHitsTriangle2(const Plane2& pl, const Vec3& p, const Vec3& q, const Vec3& a,
                          const Vec3& b, const Vec3& c) {
  return pointInTriangle2(pl, p, a, b, c) || pointInTriangle2(pl, q, a, b, c) ||
         segmentsIntersect2(pl, p, q, a, b) || segmentsIntersect2(pl, p, q, b, c) ||
         segmentsIntersect2(pl, p, q, c, a);
}

// Whether the ray from v through r lies in the closed sector of triangle (v, p, q) at v.
bool inSector2(const Plane2& pl, const Vec3& v, const Vec3& p, const Vec3& q, const Vec3& r) {
  const bool ccw = pl.o(v, p, q) > 0;
  const Vec3& lo = ccw ? p : q;
  const Vec3& hi = ccw ? q : p;
  return pl.o(v, lo, r) >= 0 && pl.o(v, r, hi) >= 0;
}

// Closed segment pq against closed triangle abc.
bool segmentHitsTriangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b,
                         const Vec3& c) {
  const int op = orient3d(a, b, c, p), oq = orient3d(a, b, c, q);
  if (op * oq > 0) return false;
  if (op == 0 && oq == 0)
    return segmentHitsTriangle2(Plane2{projectionAxis(a, b, c)}, p, q, a, b, c);
  // The segment crosses the plane once; the crossing is inside the triangle when line pq passes
  // each edge on the same side (zero: through an edge or a corner).
  const int s1 = orient3d(p, q, a, b), s2 = orient3d(p, q, b, c), s3 = orient3d(p, q, c, a);
  const bool anyPositive = s1 > 0 || s2 > 0 || s3 > 0;
  const bool anyNegative = s1 < 0 || s2 < 0 || s3 < 0;
  return !(anyPositive && anyNegative);
}

bool allOnOneSide(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& x, const Vec3& y,
                  const Vec3& z) {
  const int sx = orient3d(a, b, c, x), sy = orient3d(a, b, c, y), sz = orient3d(a, b, c, z);
  return (sx > 0 && sy > 0 && sz > 0) || (sx < 0 && sy < 0 && sz < 0);
}

// Closed triangles without shared vertices: they meet iff an edge of one meets the other.
bool disjointIntersect(const Vec3 (&t)[3], const Vec3 (&u)[3]) {
  if (allOnOneSide(t[0], t[1], t[2], u[0], u[1], u[2])) return false;
  if (allOnOneSide(u[0], u[1], u[2], t[0], t[1], t[2])) return false;
  for (int k = 0; k < 3; ++k) {
    if (segmentHitsTriangle(t[k], t[(k + 1) % 3], u[0], u[1], u[2])) return true;
    if (segmentHitsTriangle(u[k], u[(k + 1) % 3], t[0], t[1], t[2])) return true;
  }
  return false;
}

// Triangles (v, a, b) and (v, c, d). Non-coplanar: their intersection is a segment from v along
// the planes' common line, and it leaves v exactly when an opposite edge meets the other
// triangle. Coplanar: near v each triangle is its angular sector, so they overlap beyond v
// exactly when a bounding ray of one sector lies in the other.
bool sharedVertexIntersect(const Vec3& v, const Vec3& a, const Vec3& b, const Vec3& c,
                           const Vec3& d) {
  const int oc = orient3d(v, a, b, c), od = orient3d(v, a, b, d);
  // c and d strictly on one side of the other's plane: the triangles meet at v alone (the
  // common case on a surface, decided by the two orientations already needed).
  if (oc * od > 0) return false;
  if (oc != 0 || od != 0) {
    return segmentHitsTriangle(a, b, v, c, d) || segmentHitsTriangle(c, d, v, a, b);
  }
  const Plane2 pl{projectionAxis(v, a, b)};
  return inSector2(pl, v, a, b, c) || inSector2(pl, v, a, b, d) || inSector2(pl, v, c, d, a) ||
         inSector2(pl, v, c, d, b);
}

// Triangles (p, q, a) and (p, q, b) on a common edge: different planes meet only on the edge's
// line; in one plane they overlap exactly when a and b lie on the same side of the edge.
bool sharedEdgeIntersect(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b) {
  if (orient3d(p, q, a, b) != 0) return false;
  const Plane2 pl{projectionAxis(p, q, a)};
  return pl.o(p, q, a) == pl.o(p, q, b);
}

// The part of a triangle on a plane x_axis = c that it touches from one side: the corners on it
// (one, two or all three), their convex hull.
struct PlanePart {
  PointId id[3];
  const Vec3* p[3];
  int n = 0;
  bool has(PointId x) const { return std::find(id, id + n, x) != id + n; }
};

// Whether the closed hulls of parts s and t of one plane (not both triangles) meet beyond the
// corners they share. Their shared corners are the triangles' shared corners.
bool planePartsIntersect(const Plane2& pl, const PlanePart& s, const PlanePart& t) {
  if (s.n > t.n) return planePartsIntersect(pl, t, s);
  int shared = 0;
  for (int i = 0; i < s.n; ++i) shared += t.has(s.id[i]);
  if (shared == s.n) return false;  // s is a face of t: they meet only there
  const Vec3* const* a = s.p;
  const Vec3* const* b = t.p;
  if (s.n == 1) {  // a point, not a corner of t
    if (t.n == 1) return *a[0] == *b[0];
    if (t.n == 2) return pl.o(*b[0], *b[1], *a[0]) == 0 && pl.between(*b[0], *b[1], *a[0]);
    return pointInTriangle2(pl, *a[0], *b[0], *b[1], *b[2]);
  }
  // s is a segment.
  if (shared == 0) {
    if (t.n == 2) return segmentsIntersect2(pl, *a[0], *a[1], *b[0], *b[1]);
    return segmentHitsTriangle2(pl, *a[0], *a[1], *b[0], *b[1], *b[2]);
  }
  // One shared endpoint v; the segment leaves v towards r. A segment from a corner of a convex
  // hull meets it beyond that corner exactly when it starts into the hull's cone there.
  const int vs = t.has(s.id[0]) ? 0 : 1;
  const Vec3& v = *a[vs];
  const Vec3& r = *a[1 - vs];
  int vt = 0;
  while (t.id[vt] != s.id[vs]) ++vt;
  if (t.n == 2) {
    const Vec3& w = *b[1 - vt];
    return pl.o(v, w, r) == 0 && (pl.between(v, w, r) || pl.between(v, r, w));
  }
  return inSector2(pl, v, *b[(vt + 1) % 3], *b[(vt + 2) % 3], r);
}

// Triangles whose extents along some axis touch at one value c lie on either side of the plane
// x_axis = c, so they can meet only in it, where each is the hull of its corners on the plane.
// Neighbouring slab triangles of a CT mesh (slices k - 1, k and k, k + 1) are such pairs, and
// this 2D test spares their 3D predicates, which are often exactly zero on lattice points.
// Returns -1 when no axis separates them so (or both lie in the plane).
int touchingAcrossAPlane(std::span<const Vec3> positions, const Triangle& t, const Triangle& u) {
  const Vec3 &t0 = positions[t[0]], &t1 = positions[t[1]], &t2 = positions[t[2]];
  const Vec3 &u0 = positions[u[0]], &u1 = positions[u[1]], &u2 = positions[u[2]];
  // From the infinities, as std::min and std::max over the corners: a NaN corner is passed over.
  const Vec3 lo = Vec3::Constant(HUGE_VAL), hi = Vec3::Constant(-HUGE_VAL);
  const Vec3 tMin = lo.cwiseMin(t0).cwiseMin(t1).cwiseMin(t2);
  const Vec3 tMax = hi.cwiseMax(t0).cwiseMax(t1).cwiseMax(t2);
  const Vec3 uMin = lo.cwiseMin(u0).cwiseMin(u1).cwiseMin(u2);
  const Vec3 uMax = hi.cwiseMax(u0).cwiseMax(u1).cwiseMax(u2);
  for (int axis = 2; axis >= 0; --axis) {
    const double tlo = tMin[axis], thi = tMax[axis], ulo = uMin[axis], uhi = uMax[axis];
    if (thi < ulo || uhi < tlo) return 0;
    if (thi != ulo && uhi != tlo) continue;
    const double c = thi == ulo ? thi : tlo;
    PlanePart ps, pu;
    for (int i = 0; i < 3; ++i) {
      if (positions[t[i]][axis] == c) ps.id[ps.n] = t[i], ps.p[ps.n++] = &positions[t[i]];
      if (positions[u[i]][axis] == c) pu.id[pu.n] = u[i], pu.p[pu.n++] = &positions[u[i]];
    }
    if (ps.n == 3 && pu.n == 3) return -1;
    return planePartsIntersect(Plane2{axis}, ps, pu) ? 1 : 0;
  }
  return -1;
}

}  // namespace

bool trianglesIntersect(std::span<const Vec3> positions, const Triangle& t, const Triangle& u) {
  if (const int touching = touchingAcrossAPlane(positions, t, u); touching >= 0) {
    return touching == 1;
  }
  return detail::trianglesIntersectIn3d(positions, t, u);
}

namespace detail {
bool trianglesIntersectIn3d(std::span<const Vec3> positions, const Triangle& t, const Triangle& u) {
  // Position of each corner of t in u (-1: not shared).
  int inU[3];
  int shared = 0;
  for (int i = 0; i < 3; ++i) {
    inU[i] = -1;
    for (int j = 0; j < 3; ++j) {
      if (t[i] == u[j]) inU[i] = j;
    }
    shared += inU[i] >= 0;
  }
  assert(shared < 3 && "duplicate triangles are not an intersection test");
  auto P = [&](PointId id) -> const Vec3& { return positions[id]; };

  if (shared == 0) {
    const Vec3 tp[3] = {P(t[0]), P(t[1]), P(t[2])};
    const Vec3 up[3] = {P(u[0]), P(u[1]), P(u[2])};
    return disjointIntersect(tp, up);
  }
  if (shared == 1) {
    const int i = inU[0] >= 0 ? 0 : (inU[1] >= 0 ? 1 : 2);
    const int j = inU[i];
    return sharedVertexIntersect(P(t[i]), P(t[(i + 1) % 3]), P(t[(i + 2) % 3]), P(u[(j + 1) % 3]),
                                 P(u[(j + 2) % 3]));
  }
  const int i = inU[0] < 0 ? 0 : (inU[1] < 0 ? 1 : 2);  // t's corner off the shared edge
  PointId other = u[0];
  for (PointId id : u) {
    if (id != t[(i + 1) % 3] && id != t[(i + 2) % 3]) other = id;
  }
  return sharedEdgeIntersect(P(t[(i + 1) % 3]), P(t[(i + 2) % 3]), P(t[i]), P(other));
}

}  // namespace detail

}  // namespace fm
