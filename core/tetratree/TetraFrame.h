#pragma once
/// @file TetraFrame.h
/// Where the tetra-tree sits: its apex (the fragment's centroid) and the three orthonormal axes
/// the octahedron of root cones is aligned with.
#include "core/geometry/Contours.h"

#include <span>

namespace fm {

struct TetraFrame {
  Vec3 apex = Vec3::Zero();  ///< mm, LPS
  Eigen::Matrix3d axes =
      Eigen::Matrix3d::Identity();  ///< orthonormal columns: local x, y, z in LPS

  /// Local coordinates (mm) of the LPS position p.
  Vec3 toLocal(const Vec3& p) const { return axes.transpose() * (p - apex); }
  /// LPS direction of the local direction d.
  Vec3 toWorldDirection(const Vec3& d) const { return axes * d; }
  /// Local direction of the LPS direction w.
  Vec3 toLocalDirection(const Vec3& w) const { return axes.transpose() * w; }
};

/// Centroid of the points (mm, LPS); the origin for no points.
Vec3 centroid(std::span<const Vec3> points);

/// The apex at the centroid, the axes on the cloud's principal axes (PCA of the points), largest
/// variance first, right-handed. Axis signs come from the third moments (skewness): x and y point
/// towards the side with the longer tail; z = x × y. So rotating the input by any rotation rotates
/// the frame with it and classification does not change.
/// Limits, by nature: axes of equal variance (a circular stack) and axes of zero skewness (a
/// mirror-symmetric shape) are not defined by the shape; there a fixed rule decides (Eigen's
/// eigenvector order; the sign making the largest LPS component positive), which is not rotation
/// invariant but is deterministic.
TetraFrame principalFrame(std::span<const Vec3> points);

/// The apex at the centroid, the axes on the scanner grid's i, j, k axes (the columns of
/// `direction`, e.g. PointCloud::frame.direction), orthonormalised.
TetraFrame scannerFrame(std::span<const Vec3> points, const Eigen::Matrix3d& direction);

}  // namespace fm
