#include "core/geometry/PointCloud.h"

#include "core/geometry/Error.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace fm {
namespace {

void requireFinite(const Contour& c, std::size_t i, const FragmentContours& fragment) {
  if (c.points[i].allFinite()) return;
  std::ostringstream msg;
  msg << "fragment " << fragment.label << " has a contour point on slice " << c.slice
      << " that is not a finite position (" << c.points[i].transpose()
      << " mm): the scan's origin, spacing or direction is not finite";
  throw InputError(msg.str());
}

/// A frame that collapses or scrambles the slices (zero, negative or non-finite spacing, singular
/// or non-finite directions) makes every later orientation test meaningless.
void requireUsableFrame(const GridFrame& f) {
  if (!f.spacing.allFinite() || (f.spacing.array() <= 0).any()) {
    std::ostringstream msg;
    msg << "the scan's voxel spacing (" << f.spacing.transpose()
        << " mm) must be positive and finite; check the image header";
    throw InputError(msg.str());
  }
  if (!f.origin.allFinite() || !f.direction.allFinite() ||
      !(std::abs(f.direction.determinant()) > 1e-6))
    throw InputError(
        "the scan's origin or axis directions are not finite, or its axes are parallel (singular "
        "direction matrix); check the image header");
}

/// Two contour points at one position (a contour repeating a point or touching itself, two
/// contours touching, slices collapsed by an extreme spacing) give the engine zero-area
/// triangles and a surface that touches itself; the imaging stage's marching squares never make
/// them.
void requireDistinctPoints(const PointCloud& cloud) {
  std::vector<PointId> order(cloud.size());
  std::iota(order.begin(), order.end(), PointId{0});
  auto less = [&](PointId a, PointId b) {
    const Vec3 &p = cloud[a].position, &q = cloud[b].position;
    return std::lexicographical_compare(p.data(), p.data() + 3, q.data(), q.data() + 3);
  };
  std::sort(order.begin(), order.end(), less);
  for (std::size_t i = 1; i < order.size(); ++i) {
    const ContourPoint &a = cloud[order[i - 1]], &b = cloud[order[i]];
    if (a.position != b.position) continue;
    std::ostringstream msg;
    msg << "two contour points lie at the same position (" << a.position.transpose()
        << " mm, slice " << a.slice << (a.contour == b.contour ? ", one contour" : ", two contours")
        << "): contours must not repeat a point or touch themselves or each other";
    throw InputError(msg.str());
  }
}

}  // namespace

PointCloud makePointCloud(const FragmentContours& fragment) {
  requireUsableFrame(fragment.frame);
  PointCloud cloud;
  cloud.frame = fragment.frame;
  cloud.points.reserve(fragment.pointCount());
  for (const Contour& c : fragment.contours) {
    if (c.points.size() < 3) continue;
    const auto contourIndex = static_cast<std::uint32_t>(cloud.contourCount());
    const auto first = static_cast<PointId>(cloud.points.size());
    const auto n = static_cast<PointId>(c.points.size());
    for (PointId i = 0; i < n; ++i) {
      requireFinite(c, i, fragment);
      cloud.points.push_back(ContourPoint{c.points[i], c.grid[i], c.slice, contourIndex,
                                          first + (i + n - 1) % n, first + (i + 1) % n});
    }
    cloud.contourStart.push_back(first + n);
  }
  requireDistinctPoints(cloud);
  return cloud;
}

}  // namespace fm
