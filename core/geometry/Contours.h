#pragma once
/// @file Contours.h
/// The method's input: the outer contours of one fragment piece, slice by slice.
/// All physical coordinates are millimetres in ITK's LPS patient frame.
#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace fm {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

/// The voxel spacings a CT volume may have, mm: no scanner makes voxels outside this (micro-CT
/// reaches a few micrometres). A header in metres or micrometres, or a corrupt one, would give
/// meshes a thousand times off; the loaders and the phantom refuse it.
inline constexpr double kMinSpacingMm = 1e-3;
inline constexpr double kMaxSpacingMm = 1e3;

/// Maps the volume's continuous grid index (i, j, k) to physical mm (LPS):
/// p = origin + direction * diag(spacing) * (i, j, k).
struct GridFrame {
  Vec3 origin = Vec3::Zero();   ///< mm, physical position of voxel (0, 0, 0)
  Vec3 spacing = Vec3::Ones();  ///< mm per index step along i, j, k
  Eigen::Matrix3d direction = Eigen::Matrix3d::Identity();  ///< columns: i, j, k axes in LPS

  Vec3 toPhysical(double i, double j, double k) const {
    return origin + direction * Vec3(spacing.x() * i, spacing.y() * j, spacing.z() * k);
  }
  /// Unit normal of the slice planes (the k axis), in LPS.
  Vec3 sliceNormal() const { return direction.col(2).normalized(); }
};

/// One closed contour on one slice. The loop is implicit (the last point connects to the first).
/// Outer contours run counter-clockwise in the slice's (i, j) index frame: the fragment lies on
/// their left.
struct Contour {
  int slice = 0;             ///< slice index k in the volume grid
  std::vector<Vec3> points;  ///< mm, LPS
  std::vector<Vec2> grid;    ///< continuous (i, j) index of each point; exact marching-squares
                             ///< positions (one coordinate integral, the other at .5)
};

/// The outer contours of one fragment piece (a connected component of one label).
struct FragmentContours {
  int label = 0;            ///< the fragment's label in the label map
  int piece = 0;            ///< 0 for the largest connected component of the label, then 1, ...
  std::int64_t voxels = 0;  ///< voxels of the piece
  std::int64_t slotVoxelsFilled = 0;  ///< voxels of one-slice slots filled before contouring
  GridFrame frame;                    ///< the volume's grid, to map contours between index and mm
  std::vector<Contour> contours;      ///< outer contours, sorted by slice
  std::vector<Contour> inner;         ///< contours removed as inner (kept for display only)

  std::size_t pointCount() const {
    std::size_t n = 0;
    for (const Contour& c : contours) n += c.points.size();
    return n;
  }
};

}  // namespace fm
