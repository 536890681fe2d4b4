#pragma once
/// @file Pipeline.h
/// A study's whole pipeline, live: volume → fragments → contours → one FragmentMesher per piece.
/// Owned by the CLI for one run, and by the viewer's document for the life of a study. Changing
/// an option re-runs only the stages after it; results of the others stay.
#include "core/imaging/ImageIO.h"
#include "core/pipeline/FragmentMesher.h"

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace fm {

struct ProgressReport {
  Stage stage = Stage::Segmentation;
  std::size_t done = 0;   ///< pieces done in this stage (per-piece stages), else 0
  std::size_t total = 0;  ///< pieces in all
};
using ProgressFn = std::function<void(const ProgressReport&)>;

/// A piece that could not be meshed, and why (one-slice fragments, degenerate contours...).
struct PieceProblem {
  int label = 0;
  int piece = 0;
  std::string message;
};

class Pipeline {
 public:
  /// Starts over on a new study. @p givenLabels, when set, replaces segmentation.
  void setStudy(Study study, LabelImage::Pointer givenLabels = nullptr);
  /// New options; the next run() re-runs the first changed stage and those after it.
  void setOptions(const PipelineOptions& options);
  const PipelineOptions& options() const { return options_; }

  /// Brings every stage up to date. Pieces are meshed in parallel (@p threads, 0 = all cores).
  /// @throws Cancelled (the previous results of unfinished stages are then stale, not lost:
  ///         the next run() redoes them), InputError for a study with no bone or empty labels
  void run(const ProgressFn& progress = {}, const std::atomic<bool>* cancel = nullptr,
           int threads = 0);

  const Study& study() const { return study_; }
  bool labelsGiven() const { return labelsGiven_; }
  LabelImage::Pointer labels() const { return labels_; }
  const std::vector<FragmentInfo>& labelInfo() const { return labelInfo_; }
  std::vector<std::unique_ptr<FragmentMesher>>& pieces() { return pieces_; }
  const std::vector<std::unique_ptr<FragmentMesher>>& pieces() const { return pieces_; }
  const std::vector<PieceProblem>& problems() const { return problems_; }
  /// The voxel mask each piece's contours came from (for the marching-cubes comparison).
  const PieceMask& mask(std::size_t piece) const { return masks_[piece]; }
  /// Seconds spent extracting the contours of each piece.
  double contourSeconds(std::size_t piece) const { return contourSeconds_[piece]; }

  /// Runs of the study-level stages (segmentation, contours); per-piece runs are in each mesher.
  std::size_t runs(Stage stage) const { return runs_[index(stage)]; }
  double seconds(Stage stage) const { return seconds_[index(stage)]; }

 private:
  void segment();
  void extract();
  /// When piece @p i's mesh crosses itself over one-slice slots (ContourOptions::slotFillDepth),
  /// re-meshes it from contours with those slots filled, and keeps that if it is better.
  void fillSlotsAndRetry(std::size_t i, const std::atomic<bool>* cancel);

  Study study_;
  bool labelsGiven_ = false;
  LabelImage::Pointer labels_;
  std::vector<FragmentInfo> labelInfo_;
  std::vector<std::unique_ptr<FragmentMesher>> pieces_;
  std::vector<PieceProblem> problems_;
  std::vector<PieceMask> masks_;
  /// Per piece, the voxels whose slots were filled (kept, so a later retry adds to them).
  std::vector<std::vector<VoxelIndex>> slotSeeds_;
  /// Per piece, the mesher and its sewing run whose crossings were last looked at (a run that
  /// re-sews nothing does not retry).
  std::vector<std::pair<const FragmentMesher*, std::size_t>> slotsTried_;
  std::vector<double> contourSeconds_;
  PipelineOptions options_;
  PipelineOptions applied_;
  std::size_t firstStale_ = 0;
  std::array<std::size_t, kStageCount> runs_{};
  StageSeconds seconds_{};
};

}  // namespace fm
