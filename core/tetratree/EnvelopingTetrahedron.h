#pragma once
/// @file EnvelopingTetrahedron.h
/// The enveloping tetrahedron of a tetra-cone (paper §2.3): the cone cut by a top cover
/// perpendicular to the cone's axis, pushed out just far enough to hold every point of the cone.
/// The sewing stage projects patch boundaries on the top cover.
#include "core/tetratree/TetraCone.h"
#include "core/tetratree/TetraFrame.h"

#include <Eigen/Geometry>

#include <array>

namespace fm {

struct EnvelopingTetrahedron {
  Vec3 apex = Vec3::Zero();  ///< mm, LPS: the tree's apex (the fragment's centroid)
  /// Unit LPS directions of the cone's three edges (its vertices v1, v2, v3).
  std::array<Vec3, 3> edges{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  /// mm, LPS: where the edges meet the top cover; all equal to the apex when height is 0.
  std::array<Vec3, 3> corners{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  Vec3 axis = Vec3::UnitZ();  ///< unit, LPS: the cone's axis, the top cover's normal (outwards)
  double height = 0.0;        ///< mm: distance from the apex to the top cover along the axis

  /// The top cover's plane: {x : axis·x + offset = 0} with offset = -(axis·apex + height).
  Eigen::Hyperplane<double, 3> coverPlane() const {
    return Eigen::Hyperplane<double, 3>(axis, -(axis.dot(apex) + height));
  }
  /// The tetrahedron's 4 corners: the apex, then the three top-cover corners.
  std::array<Vec3, 4> vertices() const { return {apex, corners[0], corners[1], corners[2]}; }
  /// True when p (mm, LPS) is inside or within toleranceMm of the tetrahedron's faces.
  bool contains(const Vec3& p, double toleranceMm) const;
};

/// The enveloping tetrahedron of `cone` (local frame of `frame`) with its top cover `height` mm
/// from the apex. The smallest one holding points P is height = max over P of axis·(p - apex):
/// that is "the distance of the farthest point" measured along the axis, the only measure for
/// which the cover touches a point.
/// @param[in] height  mm, >= 0
EnvelopingTetrahedron envelopingTetrahedron(const TetraCone& cone, const TetraFrame& frame,
                                            double height);

}  // namespace fm
