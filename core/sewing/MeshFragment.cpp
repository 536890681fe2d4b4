#include "core/sewing/MeshFragment.h"

#include "core/patches/IsolatedRuns.h"
#include "core/patches/Patch.h"
#include "core/sewing/SewFragment.h"
#include "core/tetratree/TetraTree.h"

namespace fm {

FragmentMesh meshFragment(const PointCloud& cloud, const MeshingOptions& options,
                          const std::atomic<bool>* cancel) {
  validate(options.patch);
  validate(options.sewing);
  const TetraTree tree = TetraTree::build(cloud, options.tree);
  const ClusterOptions clusterOptions =
      options.cluster ? *options.cluster : clusterOptionsFor(cloud.frame);

  // Clusters of every leaf, pooled so that isolated runs can move to the cluster of another cone
  // (paper section 3: reclassification); a cluster stays with the leaf it was found in.
  std::vector<std::vector<PointId>> clusters;
  std::vector<NodeId> clusterLeaf;
  FragmentMesh out;
  for (NodeId leaf : tree.leaves()) {
    ++out.leaves;
    for (auto& cluster : euclideanClusters(cloud, tree.points(leaf), clusterOptions)) {
      clusters.push_back(std::move(cluster));
      clusterLeaf.push_back(leaf);
    }
  }
  const AbsorbResult absorbed =
      options.reclassifyIsolatedRuns
          ? absorbIsolatedRuns(cloud, clusters, options.patch.isolatedRunMaxPoints)
          : AbsorbResult{};

  std::vector<LeafPatches> patches;
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    if (clusters[c].empty()) continue;
    ++out.clusters;
    if (patches.empty() || patches.back().leaf != clusterLeaf[c])
      patches.push_back({clusterLeaf[c], {}});
    PatchStats stats;
    patches.back().patches.push_back(buildPatch(cloud, clusters[c], options.patch, &stats));
    out.patchStats.add(stats);
  }
  out.patchStats.absorbedRuns = absorbed.runs;
  out.patchStats.absorbedPoints = absorbed.points;
  out.sewing = sewFragment(cloud, tree, patches, options.sewing, cancel);
  return out;
}

}  // namespace fm
