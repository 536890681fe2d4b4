#pragma once
/// @file Triangle.h
/// A patch triangle: three contour points by identity. Patches never create or move vertices.
#include "core/geometry/PointCloud.h"

#include <array>

namespace fm {

/// Vertex ids into the PointCloud the triangle was built from, in the order that makes its
/// normal (right-hand rule, physical mm) point out of the bone.
using Triangle = std::array<PointId, 3>;

}  // namespace fm
