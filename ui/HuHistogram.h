#pragma once
/// @file HuHistogram.h
/// The study's HU histogram (log counts) with the bone threshold marked. It is counted in a
/// worker thread (a 512 × 512 × 274 CT takes about a third of a second). Dragging the marker (or
/// clicking anywhere on the histogram) sets the threshold through the controller, as the tuning
/// panel does: each step shows at once, and the pipeline re-runs once after the drag pauses.
#include "core/imaging/ImageTypes.h"
#include "ui/Controller.h"

#include <QWidget>

#include <memory>
#include <utility>
#include <vector>

class QThread;

namespace fm::ui {

/// Min and max of every voxel of @p image. (fm::valueRange scans the image's requested region,
/// which a filter run on the shared CT may have narrowed to a crop.)
std::pair<float, float> voxelRange(const HuImage& image);

class HuHistogram : public QWidget {
  Q_OBJECT

 public:
  HuHistogram(Controller& controller, QWidget* parent = nullptr);
  ~HuHistogram() override;

  /// The HU value at widget x (unrounded), and the x of a HU value.
  double huAt(double x) const;
  double xOf(double hu) const;
  /// Voxels counted per bin (empty before a study is open and while counting).
  const std::vector<std::size_t>& counts() const { return counts_; }
  double binWidthHu() const { return binHu_; }

  QSize sizeHint() const override { return {300, 90}; }

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;

 private:
  void takeStudy();
  void startCounting();
  void countingFinished();
  double threshold() const;
  void setThresholdAt(double x);
  QRectF plotRect() const;

  Controller& controller_;
  HuImage::Pointer ct_;  ///< the study counted (shared: stays valid while the worker runs)
  std::vector<std::size_t> counts_;
  double loHu_ = -1000, hiHu_ = 3000, binHu_ = 10;
  bool dragging_ = false;
  struct Counts {
    double loHu = 0, hiHu = 0;
    std::vector<std::size_t> counts;
  };
  QThread* worker_ = nullptr;
  std::shared_ptr<Counts> result_;
  HuImage::Pointer counting_;  ///< the study the worker counts
};

}  // namespace fm::ui
