#pragma once
/// @file PatchInvariants.h
/// Test helper: the invariants every patch must satisfy, as one gtest assertion.
#include "core/patches/Patch.h"

#include <gtest/gtest.h>

#include <span>

namespace fm::test {

/// Manifold (no edge in > 2 triangles), consistently oriented, no duplicate or degenerate
/// triangle, each triangle on two consecutive slices with vertices from the cluster and its
/// in-slice edge a contour edge oriented outward, and every cluster point either in a triangle or
/// listed once as unsewn (never both).
::testing::AssertionResult isSoundPatch(const PointCloud& cloud, const Patch& patch,
                                        std::span<const PointId> cluster);

/// Fraction of triangles whose normal (physical mm) points away from the vertical axis through
/// @p axis (x, y in mm): 1 for a tube oriented outward.
double outwardFraction(const PointCloud& cloud, const Patch& patch, Vec2 axis);

}  // namespace fm::test
