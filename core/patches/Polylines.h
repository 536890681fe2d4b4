#pragma once
/// @file Polylines.h
/// A cluster's points split into connected polylines, slice by slice (paper 2.4, first step).
#include "core/geometry/PointCloud.h"

#include <cstdint>
#include <span>
#include <vector>

namespace fm {

/// A maximal run of consecutive contour points that all lie in the cluster.
struct Polyline {
  std::vector<PointId> points;  ///< contour (counter-clockwise) order
  bool closed = false;          ///< the whole contour lies in the cluster: points.back() -> front()
  int slice = 0;                ///< slice index k of every point
  std::uint32_t contour = 0;    ///< contour index of every point
};

/// The polylines of one slice, ordered by contour index then by first point id.
struct SlicePolylines {
  int slice = 0;
  std::vector<Polyline> polylines;
};

/// Splits @p cluster into polylines using the contours' prev/next links: a run stops where the
/// contour leaves the cluster; a contour wholly inside the cluster is one closed polyline that
/// starts at its smallest id.
/// @param[in] cloud    the fragment's points
/// @param[in] cluster  point ids (any order; duplicates are ignored)
/// @return one entry per slice that has cluster points, sorted by slice
/// @throws InputError if an id is not a point of @p cloud
std::vector<SlicePolylines> extractPolylines(const PointCloud& cloud,
                                             std::span<const PointId> cluster);

/// The polyline as an open sequence of points for sewing. An open polyline is returned as is
/// (@p start must be 0); a closed one is cut at points[start] and repeats that point at the end, so
/// sewing the sequence to its end closes the loop.
std::vector<PointId> sewingSequence(const Polyline& polyline, std::size_t start = 0);

}  // namespace fm
