#pragma once
/// @file Simplify.h
/// Contour simplification that keeps a subset of the original points (never moves one).
#include "core/geometry/Contours.h"

namespace fm {

/// Douglas–Peucker on a closed contour: drops points whose removal moves the polyline by at most
/// @p toleranceMm (mm, measured in the slice plane). At least 4 points are kept when the contour
/// has them. A tolerance <= 0 returns the contour unchanged.
Contour simplifyContour(const Contour& contour, double toleranceMm);

}  // namespace fm
