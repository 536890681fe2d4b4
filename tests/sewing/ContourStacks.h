#pragma once
/// @file ContourStacks.h
/// Test helper: point clouds of analytic solids sliced into contour stacks (in mm), with the
/// solid's exact volume to compare a mesh against.
#include "core/geometry/PointCloud.h"

#include <functional>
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

/// Outer contours of a binary slice image by marching squares on pixel centres (points at the
/// midpoints between an inside and an outside pixel centre: one coordinate integral, the other
/// at .5), counter-clockwise with the inside on the left; diagonal neighbours are not joined.
/// @param inside  inside(i, j) for 0 <= i < nx, 0 <= j < ny; pixels outside the grid are outside
std::vector<std::vector<Vec2>> marchingSquares(int nx, int ny,
                                               const std::function<bool(int, int)>& inside);

/// The solid {f(x, y, z) <= 0} (mm) voxelized on a grid of @p spacing over the box
/// [-half, half]^3 and contoured slice by slice, as the imaging stage would do; the volume is
/// the analytic one passed in.
Stack voxelized(std::string name, const std::function<double(const Vec3&)>& f, const Vec3& half,
                const Vec3& spacing, double volumeMm3);

Stack voxelSphere();  ///< R 18 mm on 0.8 x 0.8 x 1.5 mm voxels
Stack voxelTorus();   ///< the standing ring on 0.7 x 0.7 x 1.2 mm voxels
Stack voxelC();       ///< a C-shaped prism on 0.6 x 0.6 x 1.5 mm voxels (concave)

}  // namespace fm::test
