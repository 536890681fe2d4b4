#include "core/sewing/EarClipping.h"

#include "core/mesh/Predicates.h"

namespace fm {
namespace {

/// Twice the signed area of the projected polygon; only its sign is used.
double signedArea2(const std::vector<Vec2>& q) {
  double s = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const Vec2& a = q[i];
    const Vec2& b = q[(i + 1) % q.size()];
    s += a.x() * b.y() - a.y() * b.x();
  }
  return s;
}

/// p inside or on the closed triangle (a, b, c) of orientation sign s.
bool inClosedTriangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c, int s) {
  return orient2d(a, b, p) * s >= 0 && orient2d(b, c, p) * s >= 0 && orient2d(c, a, p) * s >= 0;
}

}  // namespace

std::optional<std::vector<Triangle>> earClip(
    const PointCloud& cloud, std::span<const PointId> loop,
    const std::function<bool(PointId, PointId)>& diagonalExists) {
  const std::size_t n = loop.size();
  if (n < 3) return std::nullopt;
  // Grid coordinates: exact for contour points on the lattice, so a straight run is seen as
  // collinear (see the header). An ear must also be strictly convex in the mm positions dropped
  // onto the coordinate plane nearest the slice plane, the numbers the validators test: points
  // off the lattice (analytic contours) are rounded differently in the two.
  const Vec3 normal = cloud.frame.sliceNormal().cwiseAbs();
  int axis = 0;
  normal.maxCoeff(&axis);
  std::vector<Vec2> q, mm;
  q.reserve(n);
  mm.reserve(n);
  for (PointId v : loop) {
    q.push_back(cloud[v].grid);
    const Vec3& p = cloud[v].position;
    mm.emplace_back(p[(axis + 1) % 3], p[(axis + 2) % 3]);
  }
  const double a2 = signedArea2(q), m2 = signedArea2(mm);
  if (a2 == 0.0 || m2 == 0.0) return std::nullopt;
  const int s = a2 > 0 ? 1 : -1, sm = m2 > 0 ? 1 : -1;

  // Doubly linked ring over loop positions.
  std::vector<std::size_t> prev(n), next(n);
  for (std::size_t i = 0; i < n; ++i) {
    prev[i] = (i + n - 1) % n;
    next[i] = (i + 1) % n;
  }
  auto g = [&](std::size_t i) -> const Vec2& { return q[i]; };
  auto convexAt = [&](std::size_t a, std::size_t i, std::size_t c) {
    return orient2d(q[a], q[i], q[c]) == s && orient2d(mm[a], mm[i], mm[c]) == sm;
  };
  auto convex = [&](std::size_t i) { return convexAt(prev[i], i, next[i]); };
  auto isEar = [&](std::size_t i) {
    if (!convex(i)) return false;
    const std::size_t a = prev[i], c = next[i];
    if (diagonalExists && diagonalExists(loop[a], loop[c])) return false;
    // Only non-convex vertices can lie in an ear of a simple polygon.
    // A second visit of a corner (a keyhole's bridge walked both ways) is that corner.
    for (std::size_t k = next[c]; k != a; k = next[k])
      if (!convex(k) && loop[k] != loop[a] && loop[k] != loop[i] && loop[k] != loop[c] &&
          inClosedTriangle(g(k), g(a), g(i), g(c), s))
        return false;
    return true;
  };

  std::vector<Triangle> out;
  out.reserve(n - 2);
  std::size_t remaining = n, i = 0, sinceEar = 0;
  while (remaining > 3) {
    if (isEar(i)) {
      out.push_back({loop[prev[i]], loop[i], loop[next[i]]});
      next[prev[i]] = next[i];
      prev[next[i]] = prev[i];
      i = prev[i];
      --remaining;
      sinceEar = 0;
    } else {
      i = next[i];
      if (++sinceEar > remaining) return std::nullopt;
    }
  }
  if (!convexAt(prev[i], i, next[i])) return std::nullopt;
  out.push_back({loop[prev[i]], loop[i], loop[next[i]]});
  return out;
}

}  // namespace fm
