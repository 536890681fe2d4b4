#pragma once
/// @file Patch.h
/// Patch generation for one cluster of one leaf cone (paper 2.4): the stage's entry point.
#include "core/geometry/PointCloud.h"
#include "core/patches/PatchOptions.h"
#include "core/patches/PatchStats.h"
#include "core/patches/Triangle.h"

#include <cstdint>
#include <span>
#include <vector>

namespace fm {

/// Why a cluster point is in no triangle.
enum class UnsewnReason : std::uint8_t {
  SingleSlice,   ///< the cluster has no points on slice k - 1 nor k + 1: nothing to sew to
  BranchEnd,     ///< its polyline found no partner on either adjacent cluster slice
  IsolatedRun,   ///< part of a tiny run (PatchOptions::isolatedRunMaxPoints): reclassify it
  BeyondFinish,  ///< its polyline was sewn, but the finish rule stopped before this point
};

struct UnsewnPoint {
  PointId id;
  UnsewnReason reason;
};

/// A polyline side the patch leaves open toward an adjacent slice that the cluster does have:
/// a branch that ends between the two slices (paper section 3). Its contour edges are patch
/// boundary edges; the sewing stage closes it (a cap over its own points, or the neighbour cone).
struct BranchEnd {
  int slice = 0;                ///< the polyline's slice
  int towardSlice = 0;          ///< slice + 1 or slice - 1: the side without partner
  bool closed = false;          ///< the polyline is a whole contour
  std::vector<PointId> points;  ///< contour order
};

struct Patch {
  std::vector<Triangle> triangles;  ///< outward in physical space; each spans slices k, k + 1
  std::vector<UnsewnPoint> unsewn;  ///< every cluster point in no triangle, ascending ids
  std::vector<BranchEnd> branchEnds;
  std::vector<std::vector<PointId>> isolatedRuns;  ///< contour order; their points are unsewn
};

/// Triangulates one cluster slice pair by slice pair (paper 2.4). Per slice: polylines
/// (Polylines.h); tiny runs beside longer polylines are set aside as isolated runs. Per pair of
/// consecutive slices present: the polylines are grouped (Pairing.h) and each group sewn
/// one-to-one (OneToOne.h) or one-to-many (Branching.h). Triangles never share an edge with two
/// others and never repeat; when the grid frame is mirrored
/// (det(direction * diag(spacing)) < 0) every triangle is flipped so that it faces out in mm.
/// @param[in]  cloud    the fragment's points
/// @param[in]  cluster  point ids of one Euclidean cluster (any order)
/// @param[in]  options  validated (InputError otherwise)
/// @param[out] stats    if non-null, overwritten with this cluster's counts
/// @throws InputError for an id outside @p cloud or invalid options
Patch buildPatch(const PointCloud& cloud, std::span<const PointId> cluster,
                 const PatchOptions& options = {}, PatchStats* stats = nullptr);

/// A readable name of @p reason ("branch end"), for reports.
const char* toString(UnsewnReason reason);

}  // namespace fm
