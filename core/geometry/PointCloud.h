#pragma once
/// @file PointCloud.h
/// The meshing engine's input: every outer-contour point of one fragment piece, with its slice
/// and its two neighbours along its contour. A point's index (PointId) is its identity for life:
/// mesh vertices carry it, so "vertices off contours" is a check of ids, not a tolerance.
#include "core/geometry/Contours.h"

#include <cstdint>
#include <vector>

namespace fm {

using PointId = std::uint32_t;

struct ContourPoint {
  Vec3 position;  ///< mm, LPS
  Vec2 grid;      ///< continuous (i, j) index in the slice (exact marching-squares position)
  int slice = 0;  ///< slice index k
  std::uint32_t contour;  ///< index of its contour in PointCloud::contourStart
  PointId prev, next;     ///< neighbours along the closed contour loop (counter-clockwise order)
};

struct PointCloud {
  std::vector<ContourPoint> points;
  /// Contour c holds the points [contourStart[c], contourStart[c + 1]); size = contours + 1.
  std::vector<PointId> contourStart{0};
  GridFrame frame;

  std::size_t size() const { return points.size(); }
  std::size_t contourCount() const { return contourStart.size() - 1; }
  const ContourPoint& operator[](PointId id) const { return points[id]; }
};

/// Flattens a fragment's outer contours into a point cloud (ids in contour order).
/// Contours with fewer than 3 points are skipped: they bound no area.
/// @throws InputError when the frame's spacing is not positive and finite, its origin or
///   directions are not finite or its direction matrix is singular, when a point is not finite,
///   or when two points share a position (a contour repeating a point or touching itself or
///   another): the exact predicates of every later stage assume finite, distinct points
PointCloud makePointCloud(const FragmentContours& fragment);

}  // namespace fm
