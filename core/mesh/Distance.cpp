#include "core/mesh/Distance.h"

#include "core/geometry/Error.h"
#include "core/mesh/TriangleTree.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace fm {
namespace {

// Uniform in [0, 1) from the top 53 bits: the standard distributions may differ between
// standard libraries, and the numbers must not.
double unit(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

std::vector<Vec3> samplePoints(const SurfaceView& s, std::size_t count, std::uint64_t seed) {
  std::vector<Vec3> points;
  std::vector<PointId> used;
  for (const Triangle& t : s.triangles) used.insert(used.end(), t.begin(), t.end());
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  points.reserve(used.size() + count);
  for (PointId v : used) points.push_back(s.positions[v]);

  std::vector<double> cumulative;
  cumulative.reserve(s.triangles.size());
  double total = 0;
  for (const Triangle& t : s.triangles) {
    const Vec3 &a = s.positions[t[0]], &b = s.positions[t[1]], &c = s.positions[t[2]];
    total += 0.5 * (b - a).cross(c - a).norm();
    cumulative.push_back(total);
  }
  if (!(total > 0)) return points;
  std::mt19937_64 rng(seed);
  for (std::size_t i = 0; i < count; ++i) {
    const double pick = unit(rng) * total;
    const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), pick);
    const std::size_t index = std::min<std::size_t>(
        static_cast<std::size_t>(it - cumulative.begin()), cumulative.size() - 1);
    const Triangle& t = s.triangles[index];
    // Uniform on the triangle: fold the unit square's upper half back onto the lower one.
    double u = unit(rng), v = unit(rng);
    if (u + v > 1) {
      u = 1 - u;
      v = 1 - v;
    }
    const Vec3& a = s.positions[t[0]];
    points.push_back(a + u * (s.positions[t[1]] - a) + v * (s.positions[t[2]] - a));
  }
  return points;
}

struct OneSided {
  double max = 0, sum = 0;
  std::size_t count = 0;
  Vec3 farthest = Vec3::Zero();
};

OneSided measure(const std::vector<Vec3>& points, const TriangleTree& tree) {
  OneSided r;
  for (const Vec3& p : points) {
    const double d = tree.nearest(p).distance;
    if (d > r.max || r.count == 0) r.max = d, r.farthest = p;
    ++r.count;
    r.sum += d;
  }
  return r;
}

}  // namespace

DistanceReport surfaceDistance(const SurfaceView& a, const SurfaceView& b,
                               const DistanceOptions& options) {
  if (a.triangles.empty() || b.triangles.empty()) {
    throw InputError("cannot measure the distance to a surface with no triangles");
  }
  const TriangleTree treeA(a.positions, a.triangles), treeB(b.positions, b.triangles);
  // Different seeds per side, so the two sample sets are independent.
  const OneSided ab = measure(samplePoints(a, options.samples, options.seed), treeB);
  const OneSided ba = measure(samplePoints(b, options.samples, options.seed + 1), treeA);
  DistanceReport r;
  r.maxAToBMm = ab.max;
  r.maxBToAMm = ba.max;
  r.hausdorffMm = std::max(ab.max, ba.max);
  r.farthestOnA = ab.farthest;
  r.farthestOnB = ba.farthest;
  r.samplesA = ab.count;
  r.samplesB = ba.count;
  r.meanAToBMm = ab.count ? ab.sum / static_cast<double>(ab.count) : 0;
  r.meanBToAMm = ba.count ? ba.sum / static_cast<double>(ba.count) : 0;
  r.meanMm = (ab.sum + ba.sum) / static_cast<double>(std::max<std::size_t>(1, ab.count + ba.count));
  return r;
}

}  // namespace fm
