#pragma once
/// @file Predicates.h
/// Exact orientation predicates on double coordinates. A floating-point evaluation is used when
/// Shewchuk's static error bound proves its sign; otherwise the determinant is evaluated exactly
/// with floating-point expansions. Contour points lie on CT grids, so coplanar and collinear
/// configurations are common and a wrong sign would miscount self-intersections.
#include "core/geometry/Contours.h"

namespace fm {

/// Sign of ((b - a) x (c - a)) . (d - a): +1 when d lies on the side that the normal of the
/// counter-clockwise triangle (a, b, c) points to, -1 on the other side, 0 when coplanar. Exact.
int orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

/// Sign of (b - a) x (c - a): +1 when (a, b, c) turn counter-clockwise, 0 when collinear. Exact.
int orient2d(const Vec2& a, const Vec2& b, const Vec2& c);

/// orient2d of the projections of a, b, c that drop coordinate @p axis (0, 1 or 2); the two kept
/// coordinates are (axis + 1) % 3 and (axis + 2) % 3, so the sign equals the sign of component
/// @p axis of (b - a) x (c - a). Exact.
int orient2dProjected(const Vec3& a, const Vec3& b, const Vec3& c, int axis);

/// True when a, b, c are exactly collinear (the triangle has zero area). Exact.
bool collinear(const Vec3& a, const Vec3& b, const Vec3& c);

namespace detail {
/// orient3d evaluated with floating-point expansions only (no filter, no shortcut for points on
/// two axis planes): the reference the tests check the fast paths against.
int orient3dFullExpansion(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
}  // namespace detail

}  // namespace fm
