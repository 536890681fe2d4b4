#pragma once
/// @file MeshFragment.h
/// The whole meshing engine for one fragment piece in one call: tetra-tree, Euclidean clusters
/// per leaf, isolated-run reclassification, patches, sewing. The CLI, the viewer and the tests
/// call this; the stages stay callable one by one for the viewer's step-through.
#include "core/geometry/PointCloud.h"
#include "core/patches/PatchOptions.h"
#include "core/patches/PatchStats.h"
#include "core/sewing/SewingOptions.h"
#include "core/sewing/SewingResult.h"
#include "core/tetratree/EuclideanClusters.h"
#include "core/tetratree/TetraTreeOptions.h"

#include <atomic>
#include <optional>

namespace fm {

struct MeshingOptions {
  TetraTreeOptions tree;
  /// Cluster threshold; unset: clusterOptionsFor(cloud.frame), scaled to the scan.
  std::optional<ClusterOptions> cluster;
  PatchOptions patch;
  /// Move isolated runs into their contour neighbours' cluster before building patches (paper
  /// section 3, "reclassifying the points"); false leaves them to the sewing stage, whose seam
  /// chains take unsewn points in their stride.
  bool reclassifyIsolatedRuns = true;
  SewingOptions sewing;
};

/// What meshFragment() returns: the sewing result plus the summed patch counts.
struct FragmentMesh {
  SewingResult sewing;
  PatchStats patchStats;
  std::size_t leaves = 0;    ///< leaves of the tetra-tree
  std::size_t clusters = 0;  ///< non-empty clusters (= patches)
};

/// Meshes one fragment piece.
/// @param[in] cloud    the piece's contour points (makePointCloud)
/// @param[in] options  every stage's options; InputError when one is out of range
/// @param[in] cancel   see sewFragment
/// @return the closed mesh (outward in mm, vertices = contour points) with its step log
/// @throws Cancelled when @p cancel became true during the sewing
FragmentMesh meshFragment(const PointCloud& cloud, const MeshingOptions& options = {},
                          const std::atomic<bool>* cancel = nullptr);

}  // namespace fm
