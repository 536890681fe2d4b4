#include "core/pipeline/FragmentMesher.h"

#include "core/patches/IsolatedRuns.h"
#include "core/tetratree/EuclideanClusters.h"

#include <tbb/parallel_for.h>
#include <algorithm>
#include <boost/container_hash/hash.hpp>
#include <chrono>
#include <unordered_map>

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
  std::vector<std::vector<PointId>> lastLeaves = std::move(clusteredLeaves_);
  std::vector<std::vector<std::vector<PointId>>> lastClusters = std::move(leafClusters_);
  clusteredLeaves_.clear();
  leafClusters_.clear();
  std::unordered_multimap<std::size_t, std::size_t> lastByHash;
  if (clusteredAtMm_ == clusterDistanceMm_ && lastLeaves.size() == lastClusters.size())
    for (std::size_t i = 0; i < lastLeaves.size(); ++i)
      lastByHash.emplace(boost::hash_range(lastLeaves[i].begin(), lastLeaves[i].end()), i);
  const std::vector<NodeId> leaves = tree_.leaves();
  std::vector<std::vector<std::vector<PointId>>> perLeaf(leaves.size());
  std::vector<char> taken(leaves.size(), 0);
  for (std::size_t i = 0; i < leaves.size(); ++i) {
    const std::span<const PointId> points = tree_.points(leaves[i]);
    const auto [first, end] =
        lastByHash.equal_range(boost::hash_range(points.begin(), points.end()));
    for (auto it = first; it != end; ++it)
      if (std::ranges::equal(lastLeaves[it->second], points)) {
        perLeaf[i] = std::move(lastClusters[it->second]);
        taken[i] = 1;
        lastByHash.erase(it);  // taken once
        break;
      }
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
  clusteredLeaves_ = std::move(leafPoints);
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
  // The last build's patches, in patchedClusters_ order, when built with these options.
  std::vector<Patch> last;
  if (patchedWith_ == options.patches)
    for (LeafPatches& lp : patches_)
      for (Patch& patch : lp.patches) last.push_back(std::move(patch));
  if (last.size() != patchedClusters_.size()) last.clear();
  std::unordered_multimap<std::size_t, std::size_t> lastByHash;
  for (std::size_t i = 0; i < last.size(); ++i)
    lastByHash.emplace(boost::hash_range(patchedClusters_[i].begin(), patchedClusters_[i].end()),
                       i);
  patches_.clear();
  patchStats_ = {};
  sewingPreparation_.clear();

  // A cluster whose points (in order) a patch was built from last time takes that patch; the
  // others' patches depend on the cloud and the cluster only: built in parallel, gathered in
  // cluster order, so the result is the same on any number of cores.
  std::vector<Patch> built(clusters_.size());
  std::vector<PatchStats> stats(clusters_.size());
  std::vector<char> taken(clusters_.size(), 0);
  for (std::size_t c = 0; c < clusters_.size(); ++c) {
    const auto [first, end] =
        lastByHash.equal_range(boost::hash_range(clusters_[c].begin(), clusters_[c].end()));
    for (auto it = first; it != end; ++it)
      if (patchedClusters_[it->second] == clusters_[c]) {
        built[c] = std::move(last[it->second]);
        stats[c] = patchedStats_[it->second];
        taken[c] = 1;
        break;
      }
  }
  tbb::parallel_for(std::size_t{0}, clusters_.size(), [&](std::size_t c) {
    if (!clusters_[c].empty() && !taken[c])
      built[c] = buildPatch(cloud_, clusters_[c], options.patches, &stats[c]);
  });
  patchedClusters_.clear();
  patchedStats_.clear();
  reusedPatches_ = 0;
  for (std::size_t c = 0; c < clusters_.size(); ++c) {
    if (clusters_[c].empty()) continue;
    patchStats_.add(stats[c]);
    reusedPatches_ += taken[c];
    patchedClusters_.push_back(clusters_[c]);
    patchedStats_.push_back(stats[c]);
    if (patches_.empty() || patches_.back().leaf != clusterLeaf_[c])
      patches_.push_back({clusterLeaf_[c], {}});
    patches_.back().patches.push_back(std::move(built[c]));
  }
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

}  // namespace fm
