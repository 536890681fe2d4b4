#pragma once
/// @file MeshFixtures.h
/// Tiny hand-made surfaces with known counts, volumes and areas, for the mesh tests.
#include "core/mesh/SelfIntersection.h"
#include "core/mesh/TriangleSoup.h"

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace fm::test {

struct Surface {
  std::vector<Vec3> points;
  TriangleSoup soup;
};

inline TriangleSoup soupOf(std::vector<Triangle> triangles) {
  TriangleSoup s;
  for (const Triangle& t : triangles) s.add(t);
  return s;
}

/// A point cloud holding @p points as one contour each (slice = rounded z), so that soups over
/// the points can be converted and checked against it.
inline PointCloud cloudOf(const std::vector<Vec3>& points) {
  PointCloud cloud;
  for (std::size_t i = 0; i < points.size(); ++i) {
    ContourPoint p;
    p.position = points[i];
    p.grid = Vec2(points[i].x(), points[i].y());
    p.slice = static_cast<int>(std::lround(points[i].z()));
    p.contour = static_cast<std::uint32_t>(i);
    p.prev = p.next = static_cast<PointId>(i);
    cloud.points.push_back(p);
    cloud.contourStart.push_back(static_cast<PointId>(i + 1));
  }
  return cloud;
}

/// Right-angled tetrahedron with legs of 6 mm at the origin: volume 36 mm^3, outward.
inline Surface tetrahedron(const Vec3& offset = Vec3::Zero()) {
  Surface s;
  s.points = {Vec3(0, 0, 0), Vec3(6, 0, 0), Vec3(0, 6, 0), Vec3(0, 0, 6)};
  for (Vec3& p : s.points) p += offset;
  s.soup = soupOf({{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}});
  return s;
}

/// Axis-aligned cube of side 2 mm at the origin, two triangles per face: volume 8 mm^3,
/// area 24 mm^2, outward. Vertex index = x + 2y + 4z over {0, 1}^3.
inline Surface cube() {
  Surface s;
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 2; ++x) s.points.emplace_back(2.0 * x, 2.0 * y, 2.0 * z);
  s.soup = soupOf({{0, 2, 3},
                   {0, 3, 1},
                   {4, 5, 7},
                   {4, 7, 6},
                   {0, 1, 5},
                   {0, 5, 4},
                   {2, 6, 7},
                   {2, 7, 3},
                   {0, 4, 6},
                   {0, 6, 2},
                   {1, 3, 7},
                   {1, 7, 5}});
  return s;
}

/// Regular octahedron with vertices at distance 3 mm on the axes: volume 36 mm^3.
inline Surface octahedron() {
  Surface s;
  s.points = {Vec3(3, 0, 0),  Vec3(-3, 0, 0), Vec3(0, 3, 0),
              Vec3(0, -3, 0), Vec3(0, 0, 3),  Vec3(0, 0, -3)};
  s.soup = soupOf(
      {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}});
  return s;
}

/// UV sphere of radius @p r (mm) with @p rings latitude bands and @p sectors longitudes, poles
/// included; outward, closed, every vertex exactly on the sphere up to rounding.
inline Surface uvSphere(double r, int rings, int sectors) {
  Surface s;
  s.points.emplace_back(0, 0, r);
  for (int i = 1; i < rings; ++i) {
    const double theta = std::numbers::pi * i / rings;
    for (int j = 0; j < sectors; ++j) {
      const double phi = 2 * std::numbers::pi * j / sectors;
      s.points.emplace_back(r * std::sin(theta) * std::cos(phi),
                            r * std::sin(theta) * std::sin(phi), r * std::cos(theta));
    }
  }
  s.points.emplace_back(0, 0, -r);
  const auto ring = [&](int i, int j) {
    return static_cast<PointId>(1 + (i - 1) * sectors + (j % sectors));
  };
  const auto south = static_cast<PointId>(s.points.size() - 1);
  for (int j = 0; j < sectors; ++j) {
    s.soup.add({0, ring(1, j), ring(1, j + 1)});
    for (int i = 1; i + 1 < rings; ++i) {
      s.soup.add({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      s.soup.add({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
    s.soup.add({ring(rings - 1, j), south, ring(rings - 1, j + 1)});
  }
  return s;
}

/// The points of a side x side x side integer grid, x fastest: index x + side (y + side z).
inline std::vector<Vec3> gridPoints(int side) {
  std::vector<Vec3> p;
  for (int z = 0; z < side; ++z)
    for (int y = 0; y < side; ++y)
      for (int x = 0; x < side; ++x) p.emplace_back(x, y, z);
  return p;
}

/// @p n random triangles of non-zero area over @p points (on a grid: coplanar, collinear and
/// touching cases everywhere, which is where a wrong predicate or a missed case shows).
inline std::vector<Triangle> randomTriangles(const std::vector<Vec3>& points, std::size_t n,
                                             std::mt19937& rng) {
  std::vector<Triangle> out;
  while (out.size() < n) {
    const Triangle t{static_cast<PointId>(rng() % points.size()),
                     static_cast<PointId>(rng() % points.size()),
                     static_cast<PointId>(rng() % points.size())};
    if (!isDegenerate(points, t)) out.push_back(t);
  }
  return out;
}

/// @p n random triangles of non-zero area over gridPoints(@p side) whose corners lie within one
/// cell of each other: a crowded soup where many touch or cross.
inline std::vector<Triangle> cellTriangles(const std::vector<Vec3>& grid, int side, std::size_t n,
                                           std::mt19937& rng) {
  auto id = [side](int x, int y, int z) { return static_cast<PointId>((z * side + y) * side + x); };
  std::vector<Triangle> out;
  while (out.size() < n) {
    const int x = static_cast<int>(rng() % (side - 1)), y = static_cast<int>(rng() % (side - 1)),
              z = static_cast<int>(rng() % (side - 1));
    Triangle t;
    for (PointId& v : t)
      v = id(x + static_cast<int>(rng() % 2), y + static_cast<int>(rng() % 2),
             z + static_cast<int>(rng() % 2));
    if (!isDegenerate(grid, t)) out.push_back(t);
  }
  return out;
}

}  // namespace fm::test
