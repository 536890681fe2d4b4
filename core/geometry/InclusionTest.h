#pragma once
/// @file InclusionTest.h
/// Feito–Torres inclusion test (Feito & Torres 1997, "Inclusion test for general polyhedra"),
/// in 2D: a polygon is covered by the signed triangles (O, V_i, V_{i+1}) built from an origin O;
/// a point is inside when the signed sum of the triangles that contain it is non-zero. Points on
/// a triangle's edge count one half (two halves from the two triangles sharing the edge), which
/// makes the sum exact for points on the segments O–V_i.
#include "core/geometry/Contours.h"

#include <span>

namespace fm {

enum class Inclusion { Outside, Inside, OnBoundary };

/// Classifies @p p against the closed polygon @p polygon (implicitly closed, any orientation,
/// self-touching allowed). Degenerate polygons (fewer than 3 vertices, zero area) contain nothing.
Inclusion feitoTorresInclusion(std::span<const Vec2> polygon, const Vec2& p);

/// Signed area of a closed polygon (positive when counter-clockwise).
double signedArea(std::span<const Vec2> polygon);

/// True when polygon @p inner lies inside polygon @p outer. The two are assumed not to cross
/// (true of marching-squares contours of one slice); the first vertex of @p inner that is not on
/// @p outer's boundary decides.
bool polygonInside(std::span<const Vec2> inner, std::span<const Vec2> outer);

}  // namespace fm
