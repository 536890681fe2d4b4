#pragma once
/// @file ContourStacks.h
/// Test helper: point clouds of analytic solids sliced into contour stacks (in mm), with the
/// solid's exact volume to compare a mesh against.
#include "core/geometry/PointCloud.h"

#include <string>
#include <vector>

namespace fm::test {

/// One outer contour in mm (x, y) on slice k, counter-clockwise.
struct MmLoop {
  int slice = 0;
  std::vector<Vec2> mm;
};

struct Stack {
  std::string name;
  PointCloud cloud;
  double volumeMm3 = 0;  ///< the analytic solid's volume
};

/// The cloud of @p loops with grid index = mm / spacing (origin 0, identity directions unless
/// @p mirrored, which flips the k axis).
PointCloud makeStackCloud(const std::vector<MmLoop>& loops, const Vec3& spacing,
                          bool mirrored = false);

Stack cylinder();          ///< r 15 mm, 25 slices of 1.5 mm
Stack sphere();            ///< R 20 mm
Stack ellipsoid();         ///< semi-axes 25, 15, 20 mm
Stack torus();             ///< standing ring: one contour splits into two and merges again
Stack cShape();            ///< a C-shaped (condyle-like, concave) cross-section, extruded
Stack shiftedCylinder();   ///< a cylinder with one slice shifted sideways by 4 mm
Stack mirroredCylinder();  ///< the cylinder in a frame whose k axis is flipped

std::vector<Stack> allStacks();

}  // namespace fm::test
