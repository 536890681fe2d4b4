#pragma once
/// @file ExactSign.h
/// Exact sign of a dot product of two double vectors. The tetra-tree's point-in-cone tests are
/// signs of d·n; an exact sign (instead of a rounded one) is what lets cones sharing a face plane,
/// parents and children, and a brute-force search all agree on which cone holds a point.
#include "core/geometry/Contours.h"

namespace fm {

/// @param[in] a, b  any finite doubles whose products neither overflow nor underflow
///                  (true for mm coordinates and the tree's integer-valued normals)
/// @return the sign (-1, 0, +1) of the exact real value a·b
int exactDotSign(const Vec3& a, const Vec3& b);

}  // namespace fm
