#include "tests/sewing/ContourStacks.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

namespace fm::test {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<Vec2> circleMm(Vec2 centre, double radius, double stepMm, double phase = 0.0) {
  const int n = std::max(8, static_cast<int>(std::ceil(2 * kPi * radius / stepMm)));
  std::vector<Vec2> out;
  for (int i = 0; i < n; ++i) {
    const double a = phase + 2 * kPi * i / n;
    out.push_back(centre + radius * Vec2(std::cos(a), std::sin(a)));
  }
  return out;
}

/// A blob between x0 and x1 with half-width h(x) (0 at both ends), counter-clockwise: along the
/// bottom (y = -h) to the right, back along the top.
template <typename H>
std::vector<Vec2> blob(double x0, double x1, H h, double stepMm) {
  const int n = std::max(6, static_cast<int>(std::ceil((x1 - x0) / stepMm)));
  std::vector<Vec2> out;
  auto x = [&](int i) { return x0 + (x1 - x0) * (1 - std::cos(kPi * i / n)) / 2; };
  for (int i = 0; i <= n; ++i) out.push_back({x(i), i == 0 || i == n ? 0.0 : -h(x(i))});
  for (int i = n - 1; i >= 1; --i) out.push_back({x(i), h(x(i))});
  return out;
}

Stack cylinderIn(bool mirrored) {
  std::vector<MmLoop> loops;
  for (int k = 0; k < 25; ++k) loops.push_back({k, circleMm({0, 0}, 15, 1.0)});
  return {mirrored ? "mirrored cylinder" : "cylinder",
          makeStackCloud(loops, {0.7, 0.7, 1.5}, mirrored), kPi * 225 * 24 * 1.5};
}

}  // namespace

PointCloud makeStackCloud(const std::vector<MmLoop>& loops, const Vec3& spacing, bool mirrored) {
  FragmentContours fragment;
  fragment.frame.spacing = spacing;
  if (mirrored) fragment.frame.direction(2, 2) = -1.0;
  for (const MmLoop& loop : loops) {
    Contour c;
    c.slice = loop.slice;
    for (const Vec2& p : loop.mm) {
      c.grid.push_back({p.x() / spacing.x(), p.y() / spacing.y()});
      c.points.push_back(fragment.frame.toPhysical(c.grid.back().x(), c.grid.back().y(), c.slice));
    }
    fragment.contours.push_back(std::move(c));
  }
  return makePointCloud(fragment);
}

Stack cylinder() {
  return cylinderIn(false);
}
Stack mirroredCylinder() {
  return cylinderIn(true);
}

Stack sphere() {
  const double R = 20, dz = 1.5;
  std::vector<MmLoop> loops;
  for (int k = 0; k <= 26; ++k) {
    const double z = (k - 13) * dz;
    loops.push_back({k, circleMm({0, 0}, std::sqrt(R * R - z * z), 1.0, 0.1 * k)});
  }
  return {"sphere", makeStackCloud(loops, {0.7, 0.7, dz}), 4.0 / 3.0 * kPi * R * R * R};
}

Stack ellipsoid() {
  const double a = 25, b = 15, c = 20, dz = 1.25;
  std::vector<MmLoop> loops;
  for (int k = 0; k <= 30; ++k) {
    const double z = (k - 15) * dz, s = std::sqrt(1 - z * z / (c * c));
    std::vector<Vec2> loop = circleMm({0, 0}, 1.0, 1.0 / (a * s));
    for (Vec2& p : loop) p = Vec2(a * s * p.x(), b * s * p.y());
    loops.push_back({k, loop});
  }
  return {"ellipsoid", makeStackCloud(loops, {0.8, 0.8, dz}), 4.0 / 3.0 * kPi * a * b * c};
}

Stack torus() {
  // Ring of radius R in the x-z plane, tube radius r: slices z = const cut one blob near the top
  // and bottom and two blobs (left and right of the hole) in the middle.
  const double R = 20, r = 8, dz = 1.0;
  std::vector<MmLoop> loops;
  for (int k = 0; k < 56; ++k) {
    const double z = (k - 27.5) * dz;
    auto h = [&](double x) {
      const double d = std::sqrt(x * x + z * z) - R;
      return std::sqrt(std::max(0.0, r * r - d * d));
    };
    const double outer = std::sqrt((R + r) * (R + r) - z * z);
    if (std::abs(z) >= R - r) {
      loops.push_back({k, blob(-outer, outer, h, 0.8)});
    } else {
      const double inner = std::sqrt((R - r) * (R - r) - z * z);
      loops.push_back({k, blob(-outer, -inner, h, 0.8)});
      loops.push_back({k, blob(inner, outer, h, 0.8)});
    }
  }
  return {"torus", makeStackCloud(loops, {0.6, 0.6, dz}), 2 * kPi * kPi * R * r * r};
}

Stack cShape() {
  // Annulus sector 20..10 mm spanning 280 degrees, open towards +x: its centroid lies in the
  // hole, outside the material (the concave case the paper's projection fails on).
  const double ro = 20, ri = 10, a0 = 40 * kPi / 180, a1 = 320 * kPi / 180, dz = 1.5;
  std::vector<Vec2> loop;
  const int no = static_cast<int>(std::ceil(ro * (a1 - a0)));
  const int ni = static_cast<int>(std::ceil(ri * (a1 - a0)));
  for (int i = 0; i <= no; ++i) {
    const double a = a0 + (a1 - a0) * i / no;
    loop.push_back(ro * Vec2(std::cos(a), std::sin(a)));
  }
  for (int i = 1; i < 10; ++i)  // a straight end: collinear points, as marching squares makes
    loop.push_back((ro - i) * Vec2(std::cos(a1), std::sin(a1)));
  for (int i = 0; i <= ni; ++i) {
    const double a = a1 - (a1 - a0) * i / ni;
    loop.push_back(ri * Vec2(std::cos(a), std::sin(a)));
  }
  for (int i = 1; i < 10; ++i) loop.push_back((ri + i) * Vec2(std::cos(a0), std::sin(a0)));
  std::vector<MmLoop> loops;
  for (int k = 0; k < 20; ++k) loops.push_back({k, loop});
  const double area = (a1 - a0) / 2 * (ro * ro - ri * ri);
  return {"C-shape", makeStackCloud(loops, {0.7, 0.7, dz}), area * 19 * dz};
}

Stack shiftedCylinder() {
  // A translated circle joins its neighbours by sheared prisms: Cavalieri keeps the volume.
  std::vector<MmLoop> loops;
  for (int k = 0; k < 20; ++k) loops.push_back({k, circleMm({k == 10 ? 4.0 : 0.0, 0}, 15, 1.0)});
  return {"shifted cylinder", makeStackCloud(loops, {0.7, 0.7, 1.5}), kPi * 225 * 19 * 1.5};
}

std::vector<std::vector<Vec2>> marchingSquares(int nx, int ny,
                                               const std::function<bool(int, int)>& inside) {
  auto in = [&](int i, int j) { return i >= 0 && j >= 0 && i < nx && j < ny && inside(i, j); };
  // Points are keyed by twice their coordinates (integers); each directed segment runs from the
  // cell side where the contour leaves an inside corner (counter-clockwise around the cell) to
  // the side where it meets the next inside corner, so the inside stays on the left.
  using Key = std::pair<int, int>;
  std::map<Key, Key> next;
  for (int i = -1; i < nx; ++i)
    for (int j = -1; j < ny; ++j) {
      const std::array<std::pair<int, int>, 4> c{{{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}}};
      std::array<bool, 4> v{};
      for (int k = 0; k < 4; ++k) v[k] = in(c[k].first, c[k].second);
      auto mid = [&](int k) {
        const auto& a = c[k];
        const auto& b = c[(k + 1) % 4];
        return Key{a.first + b.first, a.second + b.second};
      };
      std::vector<int> starts, ends;
      for (int k = 0; k < 4; ++k) {
        if (v[k] && !v[(k + 1) % 4]) starts.push_back(k);
        if (!v[k] && v[(k + 1) % 4]) ends.push_back(k);
      }
      // Each start side pairs with the end side just before it (clockwise): the inside corner
      // between them is cut off alone, so diagonal neighbours stay apart.
      for (int s0 : starts) {
        int e = (s0 + 3) % 4;
        while (std::find(ends.begin(), ends.end(), e) == ends.end()) e = (e + 3) % 4;
        next[mid(s0)] = mid(e);
      }
    }
  std::vector<std::vector<Vec2>> loops;
  std::set<Key> done;
  for (const auto& [start, unused] : next) {
    if (done.count(start)) continue;
    std::vector<Vec2> loop;
    for (Key k = start; !done.count(k); k = next.at(k)) {
      done.insert(k);
      loop.emplace_back(k.first / 2.0, k.second / 2.0);
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

Stack voxelized(std::string name, const std::function<double(const Vec3&)>& f, const Vec3& half,
                const Vec3& spacing, double volumeMm3) {
  const int nx = static_cast<int>(2 * half.x() / spacing.x()) + 1;
  const int ny = static_cast<int>(2 * half.y() / spacing.y()) + 1;
  const int nz = static_cast<int>(2 * half.z() / spacing.z()) + 1;
  auto mm = [&](int i, int j, int k) {
    return Vec3(-half.x() + i * spacing.x(), -half.y() + j * spacing.y(),
                -half.z() + k * spacing.z());
  };
  FragmentContours fragment;
  fragment.frame.spacing = spacing;
  fragment.frame.origin = -half;
  for (int k = 0; k < nz; ++k)
    for (const std::vector<Vec2>&loop :
         marchingSquares(nx, ny, [&](int i, int j) { return f(mm(i, j, k)) <= 0; })) {
      Contour c;
      c.slice = k;
      c.grid = loop;
      for (const Vec2& g : loop) c.points.push_back(fragment.frame.toPhysical(g.x(), g.y(), k));
      fragment.contours.push_back(std::move(c));
    }
  return {std::move(name), makePointCloud(fragment), volumeMm3};
}

Stack voxelSphere() {
  return voxelized(
      "voxel sphere", [](const Vec3& p) { return p.norm() - 18.0; }, {20, 20, 20}, {0.8, 0.8, 1.5},
      4.0 / 3.0 * kPi * 18 * 18 * 18);
}

Stack voxelTorus() {
  const double R = 20, r = 8;
  return voxelized(
      "voxel torus",
      [=](const Vec3& p) {
        const double d = std::hypot(p.x(), p.z()) - R;
        return std::hypot(d, p.y()) - r;
      },
      {30, 10, 30}, {0.7, 0.7, 1.2}, 2 * kPi * kPi * R * r * r);
}

Stack voxelC() {
  // Annulus sector 20..10 mm over 280 degrees, open towards +x, 29 mm tall: its end faces lie on
  // slices, so the stack spans the whole prism.
  const double ro = 20, ri = 10, open = 40 * kPi / 180, h = 14.5;
  return voxelized(
      "voxel C-shape",
      [=](const Vec3& p) {
        const double r = std::hypot(p.x(), p.y());
        const double a = std::abs(std::atan2(p.y(), p.x()));
        const bool in = r >= ri && r <= ro && a >= open && std::abs(p.z()) <= h;
        return in ? -1.0 : 1.0;
      },
      {22, 22, 16}, {0.6, 0.6, 1.5}, (2 * kPi - 2 * open) / 2 * (ro * ro - ri * ri) * 2 * h);
}

std::vector<Stack> allStacks() {
  return {cylinder(), sphere(),          ellipsoid(),       torus(),
          cShape(),   shiftedCylinder(), mirroredCylinder()};
}

}  // namespace fm::test
