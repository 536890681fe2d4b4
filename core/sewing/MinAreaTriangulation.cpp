#include "core/sewing/MinAreaTriangulation.h"

#include "core/mesh/Predicates.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <limits>

namespace fm {

std::optional<std::vector<Triangle>> minAreaTriangulation(
    const PointCloud& cloud, std::span<const PointId> loop,
    const std::function<bool(PointId, PointId)>& edgeExists,
    const std::function<double(std::size_t, std::size_t, std::size_t)>& weight) {
  const std::size_t n = loop.size();
  if (n < 3) return std::nullopt;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  auto p = [&](std::size_t i) -> const Vec3& { return cloud[loop[i]].position; };
  // Three points of one slice are tested in grid coordinates, exact for contour points: in mm a
  // non-dyadic spacing leaves a straight run nearly collinear, and a sliver over it flips when
  // binary STL rounds the coordinates to float (see EarClipping.h).
  auto flat = [&](std::size_t i, std::size_t k, std::size_t j) {
    const ContourPoint &a = cloud[loop[i]], &b = cloud[loop[k]], &c = cloud[loop[j]];
    return (a.slice == b.slice && b.slice == c.slice && orient2d(a.grid, b.grid, c.grid) == 0) ||
           collinear(p(i), p(k), p(j));
  };
  // usable[i][j]: the chord (i, j) may be an edge: a loop edge, or a diagonal not in the mesh.
  std::vector<std::uint8_t> usable(n * n, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const bool loopEdge = j == i + 1 || (i == 0 && j == n - 1);
      usable[i * n + j] = loopEdge || !(edgeExists && edgeExists(loop[i], loop[j])) ? 1 : 0;
    }
  std::vector<double> cost(n * n, kInf);
  std::vector<std::uint32_t> split(n * n, 0);
  for (std::size_t i = 0; i + 1 < n; ++i) cost[i * n + i + 1] = 0.0;
  for (std::size_t len = 2; len < n; ++len)
    for (std::size_t i = 0; i + len < n; ++i) {
      const std::size_t j = i + len;
      if (!usable[i * n + j]) continue;
      for (std::size_t k = i + 1; k < j; ++k) {
        const double c = cost[i * n + k] + cost[k * n + j];
        if (c == kInf || flat(i, k, j)) continue;
        const double t =
            c + (weight ? weight(i, k, j) : 0.5 * (p(k) - p(i)).cross(p(j) - p(i)).norm());
        if (t < cost[i * n + j]) {
          cost[i * n + j] = t;
          split[i * n + j] = static_cast<std::uint32_t>(k);
        }
      }
    }
  if (cost[n - 1] == kInf) return std::nullopt;
  std::vector<Triangle> out;
  out.reserve(n - 2);
  std::vector<std::pair<std::size_t, std::size_t>> stack{{0, n - 1}};
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    if (j < i + 2) continue;
    const std::size_t k = split[i * n + j];
    out.push_back({loop[i], loop[k], loop[j]});
    stack.push_back({i, k});
    stack.push_back({k, j});
  }
  return out;
}

}  // namespace fm
