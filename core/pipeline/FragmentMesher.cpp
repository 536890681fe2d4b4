#include "core/pipeline/FragmentMesher.h"

#include "core/patches/IsolatedRuns.h"
#include "core/tetratree/EuclideanClusters.h"

#include <tbb/parallel_for.h>
#include <algorithm>
#include <chrono>
#include <limits>
#include <sstream>
#include <utility>

namespace fm {
namespace {

class StageTimer {
 public:
  StageTimer(StageSeconds& seconds, std::array<std::size_t, kStageCount>& runs, Stage stage)
      : seconds_(seconds), stage_(stage), start_(std::chrono::steady_clock::now()) {
    ++runs[index(stage)];
  }
  ~StageTimer() {
    seconds_[index(stage_)] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  StageSeconds& seconds_;
  Stage stage_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

FragmentMesher::FragmentMesher(FragmentContours contours)
    : contours_(std::move(contours)), cloud_(makePointCloud(contours_)) {
  if (cloud_.size() == 0)
    throw InputError("fragment " + std::to_string(contours_.label) + " piece " +
                     std::to_string(contours_.piece) +
                     " has no contour of 3 or more points to mesh");
}

void FragmentMesher::invalidateFrom(Stage stage) {
  firstStale_ = std::min(firstStale_, std::max(index(stage), index(Stage::Tree)));
}

void FragmentMesher::update(const PipelineOptions& options, const std::atomic<bool>* cancel) {
  if (hasTree_) firstStale_ = std::min(firstStale_, firstChangedStage(applied_, options));
  cancel_ = cancel;
  auto checkCancel = [&] {
    if (cancel && cancel->load()) throw Cancelled();
  };
  using Step = void (FragmentMesher::*)(const PipelineOptions&);
  constexpr std::pair<Stage, Step> steps[] = {{Stage::Tree, &FragmentMesher::buildTree},
                                              {Stage::Clusters, &FragmentMesher::buildClusters},
                                              {Stage::Patches, &FragmentMesher::buildPatches},
                                              {Stage::Sewing, &FragmentMesher::sew},
                                              {Stage::Validation, &FragmentMesher::validateMesh}};
  for (const auto& [stage, step] : steps) {
    if (index(stage) < firstStale_) continue;
    checkCancel();
    StageTimer timer(seconds_, runs_, stage);
    (this->*step)(options);
    firstStale_ = index(stage) + 1;
  }
  applied_ = options;
}

void FragmentMesher::buildTree(const PipelineOptions& options) {
  // The tree stays live: option changes update it in place (its revision tells the viewer).
  if (!hasTree_) {
    tree_ = TetraTree::build(cloud_, options.tree);
    hasTree_ = true;
  } else {
    tree_.setOptions(options.tree);
  }
}

void FragmentMesher::buildClusters(const PipelineOptions& options) {
  clusterDistanceMm_ = options.clusterDistanceMm > 0 ? options.clusterDistanceMm
                                                     : clusterOptionsFor(cloud_.frame).distanceMm;
  clusters_.clear();
  clusterLeaf_.clear();
  // Each leaf's clusters depend on its own points (in order) and the distance only: a leaf whose
  // points the last clustering met takes its clusters, the others' are found in parallel, and
  // all are gathered in leaf order. The last clustering's are taken out first: should this one
  // throw, none is left half moved.
  PointListIndex last = std::exchange(clusteredLeaves_, {});
  std::vector<std::vector<std::vector<PointId>>> lastClusters = std::exchange(leafClusters_, {});
  if (clusteredAtMm_ != clusterDistanceMm_ || last.size() != lastClusters.size()) last = {};
  const std::vector<NodeId> leaves = tree_.leaves();
  std::vector<std::vector<std::vector<PointId>>> perLeaf(leaves.size());
  std::vector<char> taken(leaves.size(), 0);
  for (std::size_t i = 0; i < leaves.size(); ++i)
    if (const auto kept = last.take(tree_.points(leaves[i]))) {
      perLeaf[i] = std::move(lastClusters[*kept]);
      taken[i] = 1;
    }
  tbb::parallel_for(std::size_t{0}, leaves.size(), [&](std::size_t i) {
    if (!taken[i])
      perLeaf[i] = euclideanClusters(cloud_, tree_.points(leaves[i]), clusterDistanceMm_);
  });
  std::vector<std::vector<PointId>> leafPoints;
  for (NodeId leaf : leaves) {
    const std::span<const PointId> points = tree_.points(leaf);
    leafPoints.emplace_back(points.begin(), points.end());
  }
  leafClusters_ = perLeaf;
  clusteredLeaves_ = PointListIndex(std::move(leafPoints));
  clusteredAtMm_ = clusterDistanceMm_;
  reusedLeaves_ = static_cast<std::size_t>(std::count(taken.begin(), taken.end(), 1));
  for (std::size_t i = 0; i < leaves.size(); ++i)
    for (auto& cluster : perLeaf[i]) {
      clusters_.push_back(std::move(cluster));
      clusterLeaf_.push_back(leaves[i]);
    }
  absorbedRuns_ = absorbIsolatedRuns(cloud_, clusters_, options.patches.isolatedRunMaxPoints).runs;
}

void FragmentMesher::buildPatches(const PipelineOptions& options) {
  // The last build's patches, in the order of the clusters they were built from, when built
  // with these options.
  std::vector<Patch> last;
  PointListIndex lastClusters = std::exchange(patchedClusters_, {});
  if (patchedWith_ == options.patches)
    for (LeafPatches& lp : patches_)
      for (Patch& patch : lp.patches) last.push_back(std::move(patch));
  if (last.size() != lastClusters.size() || last.size() != patchedStats_.size()) lastClusters = {};
  patches_.clear();
  patchStats_ = {};
  sewingPreparation_.clear();

  // A cluster whose points (in order) a patch was built from last time takes that patch; the
  // others' patches depend on the cloud and the cluster only: built in parallel, gathered in
  // cluster order, so the result is the same on any number of cores.
  std::vector<Patch> built(clusters_.size());
  std::vector<PatchStats> stats(clusters_.size());
  std::vector<char> taken(clusters_.size(), 0);
  for (std::size_t c = 0; c < clusters_.size(); ++c)
    if (const auto kept = lastClusters.take(clusters_[c])) {
      built[c] = std::move(last[*kept]);
      stats[c] = patchedStats_[*kept];
      taken[c] = 1;
    }
  tbb::parallel_for(std::size_t{0}, clusters_.size(), [&](std::size_t c) {
    if (!clusters_[c].empty() && !taken[c])
      built[c] = buildPatch(cloud_, clusters_[c], options.patches, &stats[c]);
  });
  std::vector<std::vector<PointId>> patched;
  patchedStats_.clear();
  reusedPatches_ = 0;
  for (std::size_t c = 0; c < clusters_.size(); ++c) {
    if (clusters_[c].empty()) continue;
    patchStats_.add(stats[c]);
    reusedPatches_ += taken[c];
    patched.push_back(clusters_[c]);
    patchedStats_.push_back(stats[c]);
    if (patches_.empty() || patches_.back().leaf != clusterLeaf_[c])
      patches_.push_back({clusterLeaf_[c], {}});
    patches_.back().patches.push_back(std::move(built[c]));
  }
  patchedClusters_ = PointListIndex(std::move(patched));
  patchedWith_ = options.patches;
}

void FragmentMesher::sew(const PipelineOptions& options) {
  sewing_ = sewFragment(cloud_, tree_, patches_, options.sewing, cancel_, true, &crossings_,
                        &sewingPreparation_);
}

void FragmentMesher::validateMesh(const PipelineOptions& options) {
  // The sewing's memo is of a soup closer to this one than the last validated (the repair and
  // the polish change a few triangles of it); taken, the sewing's result does not keep a copy.
  if (!sewing_.crossingMemo.empty()) crossings_ = std::move(sewing_.crossingMemo);
  sewing_.crossingMemo = {};
  report_ = validate(cloud_, sewing_.soup, options.validation, &crossings_);
}

std::string FragmentMesher::emptyMeshReason(double toleranceMm) const {
  if (!sewing_.soup.triangles.empty()) return {};
  if (contours_.contours.empty()) return "it has no contour to sew";
  int first = std::numeric_limits<int>::max(), last = std::numeric_limits<int>::min();
  for (const Contour& c : contours_.contours) {
    first = std::min(first, c.slice);
    last = std::max(last, c.slice);
  }
  std::ostringstream why;
  why << "its sewing left no triangle: ";
  const std::size_t contours = contours_.contours.size();
  if (sewing_.counts.flatContours >= contours)
    // Every contour was capped on both sides and left out (SewingCounts::flatContours).
    why << "each of its " << contours << " contours (slices " << first << "-" << last << ", "
        << contours_.voxels
        << " voxels) was left out as a flat sliver, sewn to no contour of a neighbouring slice, "
           "so no surface is left";
  else
    why << "its " << contours << " contours (slices " << first << "-" << last << ", "
        << contours_.voxels << " voxels) gave no surface";
  if (toleranceMm > 0)
    why << "; the contours were simplified at a tolerance of " << toleranceMm
        << " mm: a lower tolerance keeps more of them (0 keeps every point)";
  why << "; if this piece matters, check the segmentation round it";
  return why.str();
}

}  // namespace fm
