#pragma once
/// @file SyntheticCloud.h
/// Test helper: point clouds from hand-made 2D loops, slice by slice.
#include "core/geometry/PointCloud.h"

#include <vector>

namespace fm::test {

/// One closed contour: (i, j) grid positions in counter-clockwise order on slice k.
struct SliceLoop {
  int slice = 0;
  std::vector<Vec2> grid;
};

/// The cloud of @p loops (contour c = loops[c], ids in loop order); positions via @p frame.
PointCloud makeCloud(const std::vector<SliceLoop>& loops, const GridFrame& frame = {});

/// @p n points counter-clockwise on a circle, the first at angle @p phaseDeg (degrees).
std::vector<Vec2> circle(Vec2 centre, double radius, int n, double phaseDeg = 0.0);

/// @p count consecutive ids of contour @p contour from its offset @p first (wrapping round).
std::vector<PointId> run(const PointCloud& cloud, std::uint32_t contour, int first, int count);

/// All ids of contour @p contour.
std::vector<PointId> whole(const PointCloud& cloud, std::uint32_t contour);

/// Concatenation, for building clusters from pieces.
std::vector<PointId> join(std::initializer_list<std::vector<PointId>> parts);

}  // namespace fm::test
