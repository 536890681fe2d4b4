#include "core/geometry/Simplify.h"

#include <algorithm>
#include <vector>

namespace fm {
namespace {

double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

/// Marks the points of (first, last) to keep, iteratively (a contour can hold 10^5 points).
void douglasPeucker(const std::vector<Vec3>& pts, std::size_t first, std::size_t last, double tol,
                    std::vector<char>& keep) {
  const std::size_t n = pts.size();
  std::vector<std::pair<std::size_t, std::size_t>> todo{{first, last}};
  while (!todo.empty()) {
    const auto [a, b] = todo.back();
    todo.pop_back();
    double worst = -1;
    std::size_t worstAt = a;
    for (std::size_t i = (a + 1) % n; i != b; i = (i + 1) % n) {
      const double d = distanceToSegment(pts[i], pts[a], pts[b]);
      if (d > worst) worst = d, worstAt = i;
    }
    if (worst > tol) {
      keep[worstAt] = 1;
      todo.emplace_back(a, worstAt);
      todo.emplace_back(worstAt, b);
    }
  }
}

}  // namespace

Contour simplifyContour(const Contour& contour, double toleranceMm) {
  const std::size_t n = contour.points.size();
  if (toleranceMm <= 0 || n <= 4) return contour;
  // Two anchors far apart split the loop into two open chains.
  std::size_t far = 0;
  double farDist = -1;
  for (std::size_t i = 1; i < n; ++i) {
    const double d = (contour.points[i] - contour.points[0]).squaredNorm();
    if (d > farDist) farDist = d, far = i;
  }
  std::vector<char> keep(n, 0);
  keep[0] = keep[far] = 1;
  douglasPeucker(contour.points, 0, far, toleranceMm, keep);
  douglasPeucker(contour.points, far, 0, toleranceMm, keep);
  // Keep at least a quadrilateral so the loop still has an inside.
  for (std::size_t step = n / 4, i = 0; std::count(keep.begin(), keep.end(), 1) < 4; i += step)
    keep[i % n] = 1;

  Contour out;
  out.slice = contour.slice;
  for (std::size_t i = 0; i < n; ++i) {
    if (!keep[i]) continue;
    out.points.push_back(contour.points[i]);
    out.grid.push_back(contour.grid[i]);
  }
  return out;
}

}  // namespace fm
