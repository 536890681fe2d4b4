#pragma once
/// @file SliceView.h
/// One CT slice (axial, coronal or sagittal) with a window/level, and the outer contours in each
/// fragment's colour, the removed inner contours on demand: on axial slices the contours of that
/// slice, on coronal and sagittal ones the points where every axial contour crosses the view's
/// plane (ContourCrossings.h). Drawn with QPainter: a slice is a 2D image, and this keeps it exact
/// and cheap.
#include "core/geometry/Contours.h"
#include "core/imaging/ImageTypes.h"
#include "ui/ContourCrossings.h"
#include "ui/Document.h"

#include <QWidget>

#include <utility>

#include <vector>

class QPainter;

namespace fm::ui {

enum class SliceAxis { Axial, Coronal, Sagittal };

struct WindowLevel {
  double window = 1800;
  double level = 400;
};
/// Presets: bone (W 1800 / L 400), soft tissue (W 400 / L 40).
WindowLevel bonePreset();
WindowLevel softTissuePreset();

class SliceView : public QWidget {
  Q_OBJECT

 public:
  explicit SliceView(Document& document, QWidget* parent = nullptr);

  void setAxis(SliceAxis axis);
  SliceAxis axis() const { return axis_; }
  void setSlice(int slice);
  int slice() const { return slice_; }
  int sliceCount() const;
  void setWindowLevel(WindowLevel wl);
  WindowLevel windowLevel() const { return wl_; }
  void setShowContours(bool show);
  void setShowInner(bool show);
  /// Outer contours drawn on the current slice (tests).
  std::size_t shownContours() const;
  /// Coronal and sagittal: the outer contours' crossings of the current slice's plane, per piece
  /// shown, in the order drawn (tests). Empty on axial slices.
  std::vector<std::pair<int, std::vector<PlaneCrossing>>> shownCrossings() const;

  QSize sizeHint() const override { return {300, 300}; }

 signals:
  void sliceChanged(int slice);
  void sliceCountChanged(int count);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  struct PieceContours {
    int piece = 0;
    std::vector<Contour> outer, inner;
  };
  void takeStudy();
  void takeContours();
  QImage sliceImage() const;
  /// Coronal and sagittal contours into @p target, @p du × @p dv pixels per voxel.
  void paintCrossings(QPainter& painter, const QRectF& target, double du, double dv) const;

  Document& document_;
  HuImage::Pointer ct_;  ///< shared with the study: stays valid while the worker replaces it
  std::vector<PieceContours> contours_;
  SliceAxis axis_ = SliceAxis::Axial;
  int slice_ = 0;
  WindowLevel wl_ = bonePreset();
  bool showContours_ = true;
  bool showInner_ = false;
};

}  // namespace fm::ui
