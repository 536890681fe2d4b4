#pragma once
/// @file Pairing.h
/// Which polylines of slice k are sewn to which of slice k + 1 (paper 2.4.3, generalised to any
/// number of polylines per slice: the paper's third open case).
#include "core/geometry/PointCloud.h"
#include "core/patches/PatchOptions.h"
#include "core/patches/Polylines.h"

#include <span>
#include <vector>

namespace fm {

/// One sewing group: a centre polyline and the polylines of the other slice sewn to it.
/// One leaf is a one-to-one strip; two or more is one-to-two generalised (Branching.h).
struct Star {
  bool centreIsLower = true;        ///< the centre lies on slice k (else on k + 1)
  std::size_t centre = 0;           ///< index into the centre's slice list
  std::vector<std::size_t> leaves;  ///< indices into the other slice's list, ascending
};

struct Pairing {
  std::vector<Star> stars;
  std::vector<std::size_t> unpairedLower;  ///< lower polylines in no star (branch ends upward)
  std::vector<std::size_t> unpairedUpper;  ///< upper polylines in no star (branch ends downward)
};

/// Groups the polylines of two consecutive slices into stars.
/// - 1 and 1: always one star (the paper's one-to-one, no threshold);
/// - otherwise a lower polyline a and an upper polyline b may be sewn when
///   min(directed mean a->b, directed mean b->a) < options.maxPairMeanDistanceMm (the directed
///   mean from a sub-polyline to the long polyline it lies along is small, the other way is not).
///   Candidate links are taken closest first: first as one-to-one pairs (so two-to-two pairs as
///   the paper does: closest pair, then the remaining two), then the still unpaired polylines join
///   a pair or a star as extra leaves when that keeps every group a star (one centre, leaves that
///   touch nothing else). Whatever has no link is unpaired.
/// Preconditions: both lists non-empty.
Pairing pairPolylines(const PointCloud& cloud, std::span<const Polyline> lower,
                      std::span<const Polyline> upper, const PatchOptions& options);

}  // namespace fm
