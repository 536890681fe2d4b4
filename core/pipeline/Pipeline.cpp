#include "core/pipeline/Pipeline.h"

#include "core/mesh/SelfIntersection.h"
#include "core/mesh/TriangleSoup.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <numeric>
#include <set>
#include <thread>

namespace fm {
namespace {

double since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Why a piece cannot be meshed, or empty when it can.
std::string unmeshable(const FragmentContours& f) {
  std::set<int> slices;
  for (const Contour& c : f.contours) slices.insert(c.slice);
  if (slices.size() < 2)
    return "it lies on a single slice (" + std::to_string(f.voxels) +
           " voxels): a one-slice fragment bounds no volume at this slice spacing";
  return {};
}

}  // namespace

void Pipeline::setStudy(Study study, LabelImage::Pointer givenLabels) {
  study_ = std::move(study);
  labelsGiven_ = givenLabels != nullptr;
  labels_ = givenLabels;
  labelInfo_.clear();
  pieces_.clear();
  problems_.clear();
  firstStale_ = labelsGiven_ ? index(Stage::Contours) : index(Stage::Segmentation);
}

void Pipeline::setOptions(const PipelineOptions& options) {
  options_ = options;
}

void Pipeline::segment() {
  Segmentation s = segmentFragments(*study_.ct, options_.segmentation);
  labels_ = s.labels;
  labelInfo_ = std::move(s.fragments);
}

void Pipeline::extract() {
  pieces_.clear();
  problems_.clear();
  masks_.clear();
  slotSeeds_.clear();
  slotsTried_.clear();
  contourSeconds_.clear();
  if (labelsGiven_) labelInfo_ = labelSizes(*labels_);
  if (labelInfo_.empty())
    throw InputError("the label map holds no label (every voxel is 0): nothing to mesh");
  const GridFrame frame = gridFrameOf(*labels_);
  for (PieceMask& mask : labelPieces(*labels_, options_.contours)) {
    const auto start = std::chrono::steady_clock::now();
    FragmentContours f = contoursOfPiece(mask, frame, options_.contours);
    const double seconds = since(start);
    const std::string why = unmeshable(f);
    if (!why.empty()) {
      problems_.push_back({f.label, f.piece, why});
      continue;
    }
    pieces_.push_back(std::make_unique<FragmentMesher>(std::move(f)));
    masks_.push_back(std::move(mask));
    slotSeeds_.emplace_back();
    slotsTried_.emplace_back(nullptr, 0);
    contourSeconds_.push_back(seconds);
  }
  if (pieces_.empty()) {
    std::string msg = "no fragment piece can be meshed:";
    for (const PieceProblem& p : problems_)
      msg += "\n  label " + std::to_string(p.label) + " piece " + std::to_string(p.piece) + ": " +
             p.message;
    if (problems_.empty()) {
      // No piece reached the contours: the labels asked for are not there, or every piece is
      // under the smallest piece meshed.
      std::string present;
      for (std::size_t i = 0; i < labelInfo_.size() && i < 12; ++i)
        present += (i ? ", " : "") + std::to_string(labelInfo_[i].label);
      if (labelInfo_.size() > 12) present += ", ...";
      bool asked = false;
      for (int label : options_.contours.labels)
        for (const FragmentInfo& f : labelInfo_) asked = asked || f.label == label;
      if (!options_.contours.labels.empty() && !asked)
        msg += " none of the labels asked for is in the label map (it holds " + present +
               "); choose among those";
      else
        msg += " every piece is smaller than " + std::to_string(options_.contours.minPieceVoxels) +
               " voxels (one-voxel specks, not bone to plan on); check the segmentation or the "
               "label map";
    }
    throw InputError(msg);
  }
}

void Pipeline::run(const ProgressFn& progress, const std::atomic<bool>* cancel, int threads) {
  if (!study_.ct) throw InputError("no study is open");
  const std::size_t changed = firstChangedStage(applied_, options_);
  if (changed <= index(Stage::Contours))
    firstStale_ =
        std::min(firstStale_, std::max(changed, labelsGiven_ ? index(Stage::Contours) : changed));
  auto report = [&](Stage s, std::size_t done) {
    if (progress) progress({s, done, pieces_.size()});
  };
  auto checkCancel = [&] {
    if (cancel && cancel->load()) throw Cancelled();
  };
  if (firstStale_ <= index(Stage::Segmentation) && !labelsGiven_) {
    checkCancel();
    report(Stage::Segmentation, 0);
    const auto start = std::chrono::steady_clock::now();
    ++runs_[index(Stage::Segmentation)];
    segment();
    seconds_[index(Stage::Segmentation)] = since(start);
    firstStale_ = index(Stage::Contours);
  }
  if (firstStale_ <= index(Stage::Contours)) {
    checkCancel();
    report(Stage::Contours, 0);
    const auto start = std::chrono::steady_clock::now();
    ++runs_[index(Stage::Contours)];
    extract();
    seconds_[index(Stage::Contours)] = since(start);
    firstStale_ = index(Stage::Tree);
  }

  // Pieces are independent: mesh them on all cores, largest first so the work balances.
  std::vector<std::size_t> order(pieces_.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return pieces_[a]->cloud().size() > pieces_[b]->cloud().size();
  });
  const unsigned workers = std::max(
      1u, std::min<unsigned>(threads > 0 ? unsigned(threads) : std::thread::hardware_concurrency(),
                             unsigned(order.size())));
  std::atomic<std::size_t> next{0}, done{0};
  std::exception_ptr failure;
  std::mutex mutex;
  auto work = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < order.size();) {
      try {
        pieces_[order[i]]->update(options_, cancel);
        fillSlotsAndRetry(order[i], cancel);
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
        next = order.size();
      }
      const std::size_t d = ++done;
      std::lock_guard lock(mutex);
      report(Stage::Sewing, d);
    }
  };
  std::vector<std::thread> pool;
  for (unsigned w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  applied_ = options_;
}

void Pipeline::fillSlotsAndRetry(std::size_t i, const std::atomic<bool>* cancel) {
  // A slot one slice thin, deep inside the bone of the slices above and below, has its floor
  // and its ceiling in one slice plane; the sewing closes both there and they cross. The
  // crossing triangles say where: the slots under their centroids, on their slices, are filled
  // and the piece is meshed again. Only pieces that cross themselves are touched, so a valid
  // mesh keeps the label map's every slot.
  const FragmentMesher& mesher = *pieces_[i];
  if (options_.contours.slotFillDepth <= 0 || mesher.report().selfIntersections == 0) return;
  const std::pair<const FragmentMesher*, std::size_t> tried{&mesher,
                                                            mesher.runs()[index(Stage::Sewing)]};
  if (slotsTried_[i] == tried) return;
  slotsTried_[i] = tried;
  const PointCloud& cloud = mesher.cloud();
  const TriangleSoup& soup = mesher.sewing().soup;
  const PieceMask& mask = masks_[i];
  std::vector<VoxelIndex> seeds = slotSeeds_[i];
  const std::size_t before = seeds.size();
  for (const auto& [a, b] : selfIntersectingPairs(positionsOf(cloud), soup.triangles))
    for (std::size_t t : {a, b}) {
      Vec2 centroid = Vec2::Zero();
      for (PointId v : soup.triangles[t]) centroid += cloud[v].grid / 3.0;
      for (PointId v : soup.triangles[t]) {
        const VoxelIndex seed{std::lround(centroid.x()) - mask.offset[0],
                              std::lround(centroid.y()) - mask.offset[1],
                              cloud[v].slice - mask.offset[2]};
        if (std::find(seeds.begin(), seeds.end(), seed) == seeds.end()) seeds.push_back(seed);
      }
    }
  if (seeds.size() == before) return;
  FragmentContours contours =
      contoursOfPiece(mask, gridFrameOf(*labels_), options_.contours, 1, seeds);
  if (contours.slotVoxelsFilled <= mesher.contours().slotVoxelsFilled) return;
  auto retry = std::make_unique<FragmentMesher>(std::move(contours));
  retry->update(options_, cancel);
  const MeshReport& was = mesher.report();
  const MeshReport& now = retry->report();
  if (std::pair{!now.valid(), now.selfIntersections} >=
      std::pair{!was.valid(), was.selfIntersections})
    return;
  slotSeeds_[i] = std::move(seeds);
  pieces_[i] = std::move(retry);
  slotsTried_[i] = {pieces_[i].get(), pieces_[i]->runs()[index(Stage::Sewing)]};
}

}  // namespace fm
