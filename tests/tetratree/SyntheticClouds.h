#pragma once
/// @file SyntheticClouds.h
/// Synthetic contour point clouds for the tetra-tree tests and benchmark: stacks of ellipses, a
/// long-bone-like shaft with bulbous ends, random clouds, lattices with points on cone planes.
#include "core/geometry/PointCloud.h"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <random>
#include <tuple>

namespace fm::test {

/// One elliptical contour on slice k (counter-clockwise), centre (cx, cy), z = k * spacing.
inline Contour ellipse(int k, double sliceSpacing, double cx, double cy, double rx, double ry,
                       int n, double jitter = 0.0, std::mt19937* rng = nullptr) {
  Contour c;
  c.slice = k;
  std::uniform_real_distribution<double> u(-jitter, jitter);
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * std::numbers::pi * i / n;
    Vec3 p(cx + rx * std::cos(t), cy + ry * std::sin(t), k * sliceSpacing);
    if (rng != nullptr) p += Vec3(u(*rng), u(*rng), 0.0);
    c.points.push_back(p);
    c.grid.emplace_back(p.x(), p.y());
  }
  return c;
}

/// A stack of equal ellipses (rx = ry: circles).
inline PointCloud ellipseStack(int slices, double rx, double ry, int pointsPerContour,
                               double sliceSpacing = 1.0) {
  FragmentContours f;
  for (int k = 0; k < slices; ++k) {
    f.contours.push_back(ellipse(k, sliceSpacing, 0, 0, rx, ry, pointsPerContour));
  }
  return makePointCloud(f);
}

struct LongBoneShape {
  int slices = 300;            ///< along the long axis
  double sliceSpacing = 1.0;   ///< mm
  double pointSpacing = 0.7;   ///< mm along a contour (marching squares at ~0.7 mm pixels)
  double shaftRadius = 12.0;   ///< mm
  double proximalBulb = 22.0;  ///< mm of extra radius at the first end (a femoral head)
  double distalBulb = 14.0;    ///< mm of extra radius at the last end (condyles)
  double distalOffset = 8.0;   ///< mm the distal bulb is off the shaft's axis (asymmetry in y)
  double jitter = 0.0;         ///< mm of uniform in-plane noise (keeps points off exact planes)
  unsigned seed = 1;
};

/// A long bone: elliptical contours along z whose radius grows into bulbous, off-axis ends, with
/// points spaced like marching-squares output (so the ends, with longer contours, are denser).
inline PointCloud longBone(const LongBoneShape& s = {}) {
  FragmentContours f;
  std::mt19937 rng(s.seed);
  for (int k = 0; k < s.slices; ++k) {
    const double t = static_cast<double>(k) / (s.slices - 1);  // 0..1 along the bone
    const double head = s.proximalBulb * std::exp(-std::pow(t / 0.08, 2));
    const double condyles = s.distalBulb * std::exp(-std::pow((1 - t) / 0.1, 2));
    const double rx = s.shaftRadius + head + 1.3 * condyles;
    const double ry = 0.8 * s.shaftRadius + 0.7 * head + condyles;
    const double cy = s.distalOffset * condyles / std::max(s.distalBulb, 1e-9);
    const double perimeter =
        std::numbers::pi * (3 * (rx + ry) - std::sqrt((3 * rx + ry) * (rx + 3 * ry)));
    const int n = std::max(8, static_cast<int>(perimeter / s.pointSpacing));
    f.contours.push_back(
        ellipse(k, s.sliceSpacing, 0.0, cy, rx, ry, n, s.jitter, s.jitter > 0 ? &rng : nullptr));
  }
  return makePointCloud(f);
}

/// A long bone of about `points` points (scales the contour density, not the shape).
inline PointCloud longBoneWithPoints(std::size_t points, unsigned seed = 1) {
  LongBoneShape s;
  s.jitter = 0.05;
  s.seed = seed;
  const double base = static_cast<double>(longBone(s).size());
  const double scale = std::sqrt(static_cast<double>(points) / base);
  s.slices = std::max(8, static_cast<int>(s.slices * scale));
  s.sliceSpacing /= scale;
  s.pointSpacing /= scale;
  return longBone(s);
}

/// n random points (anisotropic Gaussian), grouped 4 by 4 into contours so the cloud is valid.
inline PointCloud randomCloud(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  FragmentContours f;
  Contour c;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 p(30 * g(rng) + 5, 15 * g(rng) - 2, 8 * g(rng) + 40 + 3 * std::abs(g(rng)));
    c.points.push_back(p);
    c.grid.emplace_back(p.x(), p.y());
    if (c.points.size() == 4 || i + 1 == n) {
      while (c.points.size() < 3) {  // a valid contour needs 3 points
        c.points.push_back(c.points.back() + Vec3(0.1, 0, 0));
        c.grid.emplace_back(c.points.back().x(), c.points.back().y());
      }
      f.contours.push_back(c);
      c = Contour{};
    }
  }
  return makePointCloud(f);
}

/// The origin and the integer lattice [-r, r]^3 in +/- pairs (p then -p), so the centroid is
/// exactly the origin: with the scanner axes, many points lie exactly on cone face planes
/// (x = 0, x = y, x = y + z, ...) and one on the apex. One contour loop over all points (the
/// tree ignores connectivity).
inline PointCloud latticePairs(int r) {
  PointCloud cloud;
  auto add = [&](const Vec3& p) {
    const auto id = static_cast<PointId>(cloud.points.size());
    cloud.points.push_back(ContourPoint{p, Vec2(p.x(), p.y()), static_cast<int>(p.z()), 0, id, id});
  };
  add(Vec3::Zero());
  for (int x = -r; x <= r; ++x) {
    for (int y = -r; y <= r; ++y) {
      for (int z = -r; z <= r; ++z) {
        const Vec3 p(x, y, z);
        // Each pair once, the positive-lexicographic member first.
        if (std::make_tuple(x, y, z) <= std::make_tuple(0, 0, 0)) continue;
        add(p);
        add(-p);
      }
    }
  }
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    const auto n = static_cast<PointId>(cloud.points.size());
    cloud.points[i].prev = static_cast<PointId>((i + n - 1) % n);
    cloud.points[i].next = static_cast<PointId>((i + 1) % n);
  }
  cloud.contourStart.push_back(static_cast<PointId>(cloud.points.size()));
  return cloud;
}

/// The cloud moved rigidly: p -> R p + t (also the grid frame, so nothing else changes).
inline PointCloud transformed(PointCloud cloud, const Eigen::Matrix3d& R, const Vec3& t) {
  for (ContourPoint& p : cloud.points) p.position = R * p.position + t;
  return cloud;
}

inline Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  return Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
}

inline Vec3 randomDirection(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  return Vec3(g(rng), g(rng), g(rng)).normalized();
}

}  // namespace fm::test
