#include "core/mesh/TriangleIntersection.h"

#include "core/mesh/Predicates.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cassert>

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

// Closed segment pq against closed triangle abc.
bool segmentHitsTriangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b,
                         const Vec3& c) {
  const int op = orient3d(a, b, c, p), oq = orient3d(a, b, c, q);
  if (op * oq > 0) return false;
  if (op == 0 && oq == 0) {
    const Plane2 pl{projectionAxis(a, b, c)};
    return pointInTriangle2(pl, p, a, b, c) || pointInTriangle2(pl, q, a, b, c) ||
           segmentsIntersect2(pl, p, q, a, b) || segmentsIntersect2(pl, p, q, b, c) ||
           segmentsIntersect2(pl, p, q, c, a);
  }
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
  if (orient3d(v, a, b, c) != 0 || orient3d(v, a, b, d) != 0) {
    return segmentHitsTriangle(a, b, v, c, d) || segmentHitsTriangle(c, d, v, a, b);
  }
  const Plane2 pl{projectionAxis(v, a, b)};
  auto inSector = [&](const Vec3& p, const Vec3& q, const Vec3& r) {
    const bool ccw = pl.o(v, p, q) > 0;
    const Vec3& lo = ccw ? p : q;
    const Vec3& hi = ccw ? q : p;
    return pl.o(v, lo, r) >= 0 && pl.o(v, r, hi) >= 0;
  };
  return inSector(a, b, c) || inSector(a, b, d) || inSector(c, d, a) || inSector(c, d, b);
}

// Triangles (p, q, a) and (p, q, b) on a common edge: different planes meet only on the edge's
// line; in one plane they overlap exactly when a and b lie on the same side of the edge.
bool sharedEdgeIntersect(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b) {
  if (orient3d(p, q, a, b) != 0) return false;
  const Plane2 pl{projectionAxis(p, q, a)};
  return pl.o(p, q, a) == pl.o(p, q, b);
}

}  // namespace

bool trianglesIntersect(std::span<const Vec3> positions, const Triangle& t, const Triangle& u) {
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

}  // namespace fm
