#include "ui/SliceView.h"

#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

#include <algorithm>

namespace fm::ui {

WindowLevel bonePreset() {
  return {1800, 400};
}
WindowLevel softTissuePreset() {
  return {400, 40};
}

SliceView::SliceView(Document& document, QWidget* parent) : QWidget(parent), document_(document) {
  setMinimumSize(200, 200);
  setAutoFillBackground(false);
  connect(&document_, &Document::resultsChanged, this, [this] {
    if (document_.pipeline().study().ct != ct_) takeStudy();
    takeContours();
    update();
  });
  connect(&document_, &Document::styleChanged, this, [this] { update(); });
  connect(&document_, &Document::busyChanged, this, [this] { update(); });
}

void SliceView::takeStudy() {
  ct_ = document_.pipeline().study().ct;
  slice_ = sliceCount() / 2;
  emit sliceCountChanged(sliceCount());
  emit sliceChanged(slice_);
}

void SliceView::takeContours() {
  contours_.clear();
  const auto& pieces = document_.pipeline().pieces();
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const FragmentContours& f = pieces[i]->contours();
    contours_.push_back({int(i), f.contours, f.inner});
  }
}

int SliceView::sliceCount() const {
  if (!ct_) return 0;
  const auto size = ct_->GetLargestPossibleRegion().GetSize();
  return int(size[axis_ == SliceAxis::Axial ? 2 : axis_ == SliceAxis::Coronal ? 1 : 0]);
}

void SliceView::setAxis(SliceAxis axis) {
  axis_ = axis;
  slice_ = sliceCount() / 2;
  emit sliceCountChanged(sliceCount());
  emit sliceChanged(slice_);
  update();
}

void SliceView::setSlice(int slice) {
  slice = std::clamp(slice, 0, std::max(0, sliceCount() - 1));
  if (slice == slice_) return;
  slice_ = slice;
  emit sliceChanged(slice_);
  update();
}

void SliceView::setWindowLevel(WindowLevel wl) {
  wl_ = wl;
  update();
}

void SliceView::setShowContours(bool show) {
  showContours_ = show;
  update();
}

void SliceView::setShowInner(bool show) {
  showInner_ = show;
  update();
}

std::size_t SliceView::shownContours() const {
  if (axis_ != SliceAxis::Axial || !showContours_) return 0;
  std::size_t n = 0;
  for (const PieceContours& p : contours_)
    n += std::size_t(std::count_if(p.outer.begin(), p.outer.end(),
                                   [&](const Contour& c) { return c.slice == slice_; }));
  return n;
}

std::vector<std::pair<int, std::vector<PlaneCrossing>>> SliceView::shownCrossings() const {
  std::vector<std::pair<int, std::vector<PlaneCrossing>>> out;
  if (axis_ == SliceAxis::Axial || !showContours_) return out;
  const CutPlane plane = axis_ == SliceAxis::Coronal ? CutPlane::Coronal : CutPlane::Sagittal;
  for (const PieceContours& p : contours_) {
    const bool known = std::size_t(p.piece) < document_.styles().size();
    if (known && !document_.style(std::size_t(p.piece)).visible) continue;
    out.emplace_back(p.piece, planeCrossings(p.outer, plane, double(slice_)));
  }
  return out;
}

QImage SliceView::sliceImage() const {
  const auto size = ct_->GetLargestPossibleRegion().GetSize();
  const int nx = int(size[0]), ny = int(size[1]), nz = int(size[2]);
  const float* voxels = ct_->GetBufferPointer();
  // Screen (u, v) → voxel (i, j, k). Axial: i right, j down; coronal and sagittal: k up.
  const int w = axis_ == SliceAxis::Sagittal ? ny : nx;
  const int h = axis_ == SliceAxis::Axial ? ny : nz;
  QImage image(w, h, QImage::Format_Grayscale8);
  const double lo = wl_.level - wl_.window / 2, scale = 255.0 / std::max(1.0, wl_.window);
  for (int v = 0; v < h; ++v) {
    uchar* row = image.scanLine(v);
    for (int u = 0; u < w; ++u) {
      std::size_t i = 0, j = 0, k = 0;
      switch (axis_) {
        case SliceAxis::Axial:
          i = std::size_t(u), j = std::size_t(v), k = std::size_t(slice_);
          break;
        case SliceAxis::Coronal:
          i = std::size_t(u), j = std::size_t(slice_), k = std::size_t(nz - 1 - v);
          break;
        case SliceAxis::Sagittal:
          i = std::size_t(slice_), j = std::size_t(u), k = std::size_t(nz - 1 - v);
          break;
      }
      const float hu = voxels[i + std::size_t(nx) * (j + std::size_t(ny) * k)];
      row[u] = uchar(std::clamp((hu - lo) * scale, 0.0, 255.0));
    }
  }
  return image;
}

void SliceView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), QColor(16, 16, 20));
  if (!ct_ || sliceCount() == 0) {
    painter.setPen(QColor(200, 200, 200));
    painter.drawText(
        rect(), Qt::AlignCenter | Qt::TextWordWrap,
        document_.busy() ? tr("Loading…") : tr("Open a study: File ▸ Open, or Help ▸ Examples"));
    return;
  }
  const QImage image = sliceImage();
  const auto spacing = ct_->GetSpacing();
  const double su = axis_ == SliceAxis::Sagittal ? spacing[1] : spacing[0];
  const double sv = axis_ == SliceAxis::Axial ? spacing[1] : spacing[2];
  // Fit the slice in mm, so that anisotropic voxels keep the anatomy's proportions.
  const double wmm = image.width() * su, hmm = image.height() * sv;
  const double zoom = std::min(width() / wmm, height() / hmm);
  const QRectF target((width() - wmm * zoom) / 2, (height() - hmm * zoom) / 2, wmm * zoom,
                      hmm * zoom);
  painter.setRenderHint(QPainter::SmoothPixmapTransform, false);
  painter.drawImage(target, image);

  painter.setPen(QColor(230, 230, 230));
  const char* axisName = axis_ == SliceAxis::Axial     ? "axial"
                         : axis_ == SliceAxis::Coronal ? "coronal"
                                                       : "sagittal";
  painter.drawText(QPointF(8, 18), tr("%1 %2 / %3   W %4 L %5")
                                       .arg(axisName)
                                       .arg(slice_)
                                       .arg(sliceCount() - 1)
                                       .arg(wl_.window)
                                       .arg(wl_.level));
  if (!showContours_) return;
  if (axis_ != SliceAxis::Axial) return paintCrossings(painter, target, su * zoom, sv * zoom);

  // Contour grid positions are continuous voxel indices: voxel centre i maps to (i + 0.5) pixels.
  auto toScreen = [&](const Vec2& g) {
    return QPointF(target.left() + (g.x() + 0.5) * su * zoom,
                   target.top() + (g.y() + 0.5) * sv * zoom);
  };
  auto drawContour = [&](const Contour& c) {
    QPainterPath path;
    for (std::size_t n = 0; n < c.grid.size(); ++n) {
      if (n == 0)
        path.moveTo(toScreen(c.grid[n]));
      else
        path.lineTo(toScreen(c.grid[n]));
    }
    path.closeSubpath();
    painter.drawPath(path);
  };
  painter.setRenderHint(QPainter::Antialiasing, true);
  for (const PieceContours& p : contours_) {
    const bool known = std::size_t(p.piece) < document_.styles().size();
    if (known && !document_.style(std::size_t(p.piece)).visible) continue;
    const QColor color = known ? document_.style(std::size_t(p.piece)).color : QColor(255, 200, 0);
    // A dark halo under the fragment colour keeps the contour visible on white cortex.
    for (const QPen& pen : {QPen(QColor(0, 0, 0, 200), 4), QPen(color.lighter(130), 2)}) {
      painter.setPen(pen);
      for (const Contour& c : p.outer)
        if (c.slice == slice_) drawContour(c);
    }
    if (!showInner_) continue;
    painter.setPen(QPen(QColor(255, 60, 200), 1.5, Qt::DashLine));
    for (const Contour& c : p.inner)
      if (c.slice == slice_) drawContour(c);
  }
}

void SliceView::paintCrossings(QPainter& painter, const QRectF& target, double du,
                               double dv) const {
  const int nz = int(ct_->GetLargestPossibleRegion().GetSize()[2]);
  // Each crossing stands for its slice's contour, which covers one slice thickness: a vertical
  // tick of that height (a dot when slices are thin on screen), centred on the slice.
  const double tick = std::max(0.0, 0.8 * dv - 3);
  auto drawAll = [&](const std::vector<PlaneCrossing>& crossings) {
    for (const PlaneCrossing& c : crossings) {
      const QPointF centre(target.left() + (c.u + 0.5) * du,
                           target.top() + (nz - 1 - c.slice + 0.5) * dv);
      // QPainter draws nothing for a zero-length line; a point takes the round pen's dot.
      if (tick < 0.5)
        painter.drawPoint(centre);
      else
        painter.drawLine(centre - QPointF(0, tick / 2), centre + QPointF(0, tick / 2));
    }
  };
  painter.setRenderHint(QPainter::Antialiasing, true);
  const CutPlane plane = axis_ == SliceAxis::Coronal ? CutPlane::Coronal : CutPlane::Sagittal;
  for (const auto& [piece, crossings] : shownCrossings()) {
    const bool known = std::size_t(piece) < document_.styles().size();
    const QColor color = known ? document_.style(std::size_t(piece)).color : QColor(255, 200, 0);
    for (const QPen& pen : {QPen(QColor(0, 0, 0, 200), 5, Qt::SolidLine, Qt::RoundCap),
                            QPen(color.lighter(130), 3, Qt::SolidLine, Qt::RoundCap)}) {
      painter.setPen(pen);
      drawAll(crossings);
    }
    if (!showInner_) continue;
    painter.setPen(QPen(QColor(255, 60, 200), 2.5, Qt::SolidLine, Qt::RoundCap));
    for (const PieceContours& p : contours_)
      if (p.piece == piece) drawAll(planeCrossings(p.inner, plane, double(slice_)));
  }
}

void SliceView::wheelEvent(QWheelEvent* event) {
  setSlice(slice_ + (event->angleDelta().y() > 0 ? 1 : -1));
  event->accept();
}

}  // namespace fm::ui
