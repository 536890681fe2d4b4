#pragma once
/// @file PolylineDistance.h
/// Point-to-point distances between polylines (mm), the quantities the sewing rules compare.
#include "core/geometry/PointCloud.h"

#include <span>

namespace fm {

/// Physical distance between two points (mm).
double distanceMm(const PointCloud& cloud, PointId a, PointId b);

/// Mean over the points of @p from of the distance to the nearest point of @p to (mm).
/// Precondition: both non-empty.
double directedMeanDistanceMm(const PointCloud& cloud, std::span<const PointId> from,
                              std::span<const PointId> to);

/// Symmetric mean distance: the average of both directed means (mm). The "average distance
/// between A and B" of the paper's finish rule. Precondition: both non-empty.
double meanDistanceMm(const PointCloud& cloud, std::span<const PointId> a,
                      std::span<const PointId> b);

/// Index in @p candidates[begin, candidates.size()) of the point nearest to @p query.
/// Ties go to the smaller index. Precondition: begin < candidates.size().
std::size_t nearestIndex(const PointCloud& cloud, PointId query,
                         std::span<const PointId> candidates, std::size_t begin = 0);

}  // namespace fm
