#include "tests/patches/SyntheticCloud.h"

#include <cmath>
#include <numbers>

namespace fm::test {

PointCloud makeCloud(const std::vector<SliceLoop>& loops, const GridFrame& frame) {
  FragmentContours fragment;
  fragment.frame = frame;
  for (const SliceLoop& loop : loops) {
    Contour c;
    c.slice = loop.slice;
    c.grid = loop.grid;
    for (const Vec2& g : loop.grid) c.points.push_back(frame.toPhysical(g.x(), g.y(), loop.slice));
    fragment.contours.push_back(std::move(c));
  }
  return makePointCloud(fragment);
}

std::vector<Vec2> circle(Vec2 centre, double radius, int n, double phaseDeg) {
  std::vector<Vec2> points;
  for (int k = 0; k < n; ++k) {
    const double a = (phaseDeg + 360.0 * k / n) * std::numbers::pi / 180.0;
    points.push_back(centre + radius * Vec2(std::cos(a), std::sin(a)));
  }
  return points;
}

std::vector<PointId> run(const PointCloud& cloud, std::uint32_t contour, int first, int count) {
  const PointId begin = cloud.contourStart[contour];
  const int n = static_cast<int>(cloud.contourStart[contour + 1] - begin);
  std::vector<PointId> ids;
  for (int k = 0; k < count; ++k) ids.push_back(begin + static_cast<PointId>((first + k) % n));
  return ids;
}

std::vector<PointId> whole(const PointCloud& cloud, std::uint32_t contour) {
  const int n = static_cast<int>(cloud.contourStart[contour + 1] - cloud.contourStart[contour]);
  return run(cloud, contour, 0, n);
}

std::vector<PointId> join(std::initializer_list<std::vector<PointId>> parts) {
  std::vector<PointId> ids;
  for (const auto& part : parts) ids.insert(ids.end(), part.begin(), part.end());
  return ids;
}

}  // namespace fm::test
