#include "core/geometry/PointCloud.h"

namespace fm {

PointCloud makePointCloud(const FragmentContours& fragment) {
  PointCloud cloud;
  cloud.frame = fragment.frame;
  cloud.points.reserve(fragment.pointCount());
  for (const Contour& c : fragment.contours) {
    if (c.points.size() < 3) continue;
    const auto contourIndex = static_cast<std::uint32_t>(cloud.contourCount());
    const auto first = static_cast<PointId>(cloud.points.size());
    const auto n = static_cast<PointId>(c.points.size());
    for (PointId i = 0; i < n; ++i) {
      cloud.points.push_back(ContourPoint{c.points[i], c.grid[i], c.slice, contourIndex,
                                          first + (i + n - 1) % n, first + (i + 1) % n});
    }
    cloud.contourStart.push_back(first + n);
  }
  return cloud;
}

}  // namespace fm
