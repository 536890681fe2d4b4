#pragma once
/// @file FragmentMesher.h
/// The live meshing of one fragment piece: contours → tetra-tree → clusters → patches → sewing →
/// report, each stage's result kept, so a changed option re-runs only the stages after it (a new
/// sewing threshold re-sews; it does not rebuild the tree).
#include "core/geometry/Error.h"
#include "core/geometry/PointCloud.h"
#include "core/mesh/Validate.h"
#include "core/patches/Patch.h"
#include "core/pipeline/PipelineOptions.h"
#include "core/pipeline/PointListIndex.h"
#include "core/sewing/SewFragment.h"
#include "core/tetratree/TetraTree.h"

#include <atomic>
#include <vector>

namespace fm {

class FragmentMesher {
 public:
  explicit FragmentMesher(FragmentContours contours);

  /// Brings every stage up to date with @p options, re-running from the first stale one.
  /// @throws Cancelled when @p cancel becomes true between stages, or during the sewing
  void update(const PipelineOptions& options, const std::atomic<bool>* cancel = nullptr);

  /// Marks @p stage and every later one stale (the next update re-runs them).
  void invalidateFrom(Stage stage);

  const FragmentContours& contours() const { return contours_; }
  const PointCloud& cloud() const { return cloud_; }
  const TetraTree& tree() const { return tree_; }
  /// Clusters of each leaf (after isolated-run absorption): clusters()[i] belongs to
  /// clusterLeaf()[i].
  const std::vector<std::vector<PointId>>& clusters() const { return clusters_; }
  const std::vector<NodeId>& clusterLeaf() const { return clusterLeaf_; }
  const std::vector<LeafPatches>& patches() const { return patches_; }
  const PatchStats& patchStats() const { return patchStats_; }
  const SewingResult& sewing() const { return sewing_; }
  const MeshReport& report() const { return report_; }
  /// Why the sewing left no triangle, naming the cause and what to do, for the report and the
  /// viewer; empty while the mesh has triangles. @p toleranceMm is the contour tolerance the
  /// contours were simplified with (ContourOptions::simplifyToleranceMm).
  std::string emptyMeshReason(double toleranceMm) const;
  /// The crossing pairs of the last soup validated (CrossingMemo.h), for the tests.
  const CrossingMemo& crossings() const { return crossings_; }
  /// How many leaves the last clustering took the clusters of from the one before (their points
  /// unchanged), for the tests.
  std::size_t reusedLeaves() const { return reusedLeaves_; }
  /// How many patches the last patch build took from the one before (their clusters' points
  /// unchanged), for the tests.
  std::size_t reusedPatches() const { return reusedPatches_; }
  /// The patches as the last sewing took them in (SewingPreparation), for the tests.
  const SewingPreparation& sewingPreparation() const { return sewingPreparation_; }
  double clusterDistanceMm() const { return clusterDistanceMm_; }
  std::size_t absorbedRuns() const { return absorbedRuns_; }

  /// How many times each stage ran (tests check that only the affected stages re-run).
  const std::array<std::size_t, kStageCount>& runs() const { return runs_; }
  /// Seconds each stage took the last time it ran.
  const StageSeconds& seconds() const { return seconds_; }

 private:
  void buildTree(const PipelineOptions& options);
  void buildClusters(const PipelineOptions& options);
  void buildPatches(const PipelineOptions& options);
  void sew(const PipelineOptions& options);
  void validateMesh(const PipelineOptions& options);

  FragmentContours contours_;
  PointCloud cloud_;
  TetraTree tree_;
  std::vector<std::vector<PointId>> clusters_;
  std::vector<NodeId> clusterLeaf_;
  std::vector<LeafPatches> patches_;
  PatchStats patchStats_;
  SewingResult sewing_;
  MeshReport report_;
  /// The crossing pairs of the last soup validated (or sewn): a re-sew or a re-patch keeps
  /// nearly every triangle, and both the repair's search and the validation's test only the
  /// pairs with a new one.
  CrossingMemo crossings_;
  /// The patches as the sewing takes them in, kept while they stand: a re-sew after a sewing
  /// option changed starts from it. Cleared with the patches.
  SewingPreparation sewingPreparation_;
  /// The cluster each patch of patches_ was built from and its counts (in patch order), and the
  /// options it was built with: the next build takes the patch of a cluster whose points did not
  /// change instead of building it again. A cluster's patch depends on the cloud, its points and
  /// the patch options only, and a new leaf size keeps most leaves, so most clusters.
  PointListIndex patchedClusters_;
  std::vector<PatchStats> patchedStats_;
  PatchOptions patchedWith_;
  std::size_t reusedPatches_ = 0;
  /// Likewise each leaf's points at the last clustering, with its clusters (before the isolated
  /// runs moved), and the distance they were found at: a leaf with the same points keeps them.
  PointListIndex clusteredLeaves_;
  std::vector<std::vector<std::vector<PointId>>> leafClusters_;
  double clusteredAtMm_ = 0;
  std::size_t reusedLeaves_ = 0;
  double clusterDistanceMm_ = 0;
  std::size_t absorbedRuns_ = 0;
  const std::atomic<bool>* cancel_ = nullptr;  ///< update()'s, for the sewing (it checks it too)

  std::size_t firstStale_ = index(Stage::Tree);
  bool hasTree_ = false;
  PipelineOptions applied_;
  std::array<std::size_t, kStageCount> runs_{};
  StageSeconds seconds_{};
};

}  // namespace fm
