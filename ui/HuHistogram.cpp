#include "ui/HuHistogram.h"

#include "core/pipeline/Parameters.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QThread>

#include <algorithm>
#include <cmath>

namespace fm::ui {
namespace {

constexpr const char* kThreshold = "segmentation.threshold_hu";

const Parameter& thresholdParameter() {
  return *findParameter(kThreshold);
}

}  // namespace

std::pair<float, float> voxelRange(const HuImage& image) {
  const float* v = image.GetBufferPointer();
  const std::size_t n = image.GetLargestPossibleRegion().GetNumberOfPixels();
  if (n == 0) return {0.0f, 0.0f};
  const auto [lo, hi] = std::minmax_element(v, v + n);
  return {*lo, *hi};
}

HuHistogram::HuHistogram(Controller& controller, QWidget* parent)
    : QWidget(parent), controller_(controller) {
  setMinimumHeight(70);
  setMouseTracking(true);  // the cursor says where the marker can be grabbed
  setToolTip(
      tr("HU histogram of the study (log counts). Drag the marker, or click, to set the "
         "bone threshold."));
  Document& document = controller_.document();
  connect(&document, &Document::resultsChanged, this, [this] {
    if (controller_.document().pipeline().study().ct != ct_) takeStudy();
  });
  connect(&document, &Document::studyChanged, this, &HuHistogram::takeStudy);
  connect(&controller_, &Controller::optionsChanged, this, [this] { update(); });
}

HuHistogram::~HuHistogram() {
  if (worker_) worker_->wait();
}

void HuHistogram::takeStudy() {
  ct_ = controller_.document().pipeline().study().ct;
  counts_.clear();
  update();
  if (ct_ && !worker_) startCounting();  // a running count starts again when it is done
}

void HuHistogram::startCounting() {
  counting_ = ct_;
  result_ = std::make_shared<Counts>();
  // The threshold's own range bounds the axis: air below -1000 and metal above 4000 say nothing
  // about where bone starts.
  const Parameter& p = thresholdParameter();
  worker_ =
      QThread::create([ct = counting_, out = result_, bin = binHu_, min = p.min, max = p.max] {
        const auto [lo, hi] = voxelRange(*ct);
        out->loHu = std::max(min, std::floor(double(lo) / bin) * bin);
        out->hiHu = std::min(max, std::ceil(double(hi) / bin) * bin + bin);
        if (out->hiHu <= out->loHu) out->hiHu = out->loHu + bin;
        out->counts.assign(std::size_t((out->hiHu - out->loHu) / bin), 0);
        const float* v = ct->GetBufferPointer();
        const std::size_t n = ct->GetLargestPossibleRegion().GetNumberOfPixels();
        for (std::size_t i = 0; i < n; ++i) {
          const double b = std::floor((double(v[i]) - out->loHu) / bin);
          if (b >= 0 && b < double(out->counts.size())) ++out->counts[std::size_t(b)];
        }
      });
  connect(worker_, &QThread::finished, this, &HuHistogram::countingFinished);
  worker_->start();
}

void HuHistogram::countingFinished() {
  worker_->deleteLater();
  worker_ = nullptr;
  if (counting_ != ct_) {
    counting_ = nullptr;
    if (ct_) startCounting();  // the study changed meanwhile
    return;
  }
  loHu_ = result_->loHu;
  hiHu_ = result_->hiHu;
  counts_ = std::move(result_->counts);
  result_.reset();
  update();
}

QRectF HuHistogram::plotRect() const {
  return QRectF(6, 4, std::max(1, width() - 12), std::max(1, height() - 20));
}

double HuHistogram::huAt(double x) const {
  const QRectF r = plotRect();
  return loHu_ + (x - r.left()) / r.width() * (hiHu_ - loHu_);
}

double HuHistogram::xOf(double hu) const {
  const QRectF r = plotRect();
  return r.left() + (hu - loHu_) / (hiHu_ - loHu_) * r.width();
}

double HuHistogram::threshold() const {
  return thresholdParameter().get(controller_.options());
}

void HuHistogram::setThresholdAt(double x) {
  const Parameter& p = thresholdParameter();
  const double hu = std::clamp(std::round(huAt(x) / p.step) * p.step, std::max(p.min, loHu_),
                               std::min(p.max, hiHu_));
  if (hu != threshold()) controller_.setParameter(kThreshold, hu);
}

void HuHistogram::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), QColor(16, 16, 20));
  const QRectF r = plotRect();
  painter.setPen(QColor(200, 200, 200));
  if (counts_.empty()) {
    painter.drawText(rect(), Qt::AlignCenter, tr("HU histogram: no study open"));
    return;
  }
  const double t = threshold();
  const double tx = std::clamp(xOf(t), r.left(), r.right());
  // Bone side of the threshold, tinted: what segmentation will keep.
  painter.fillRect(QRectF(tx, r.top(), r.right() - tx, r.height()), QColor(242, 142, 43, 40));

  double top = 0;
  for (std::size_t c : counts_) top = std::max(top, std::log10(1.0 + double(c)));
  QPainterPath bars;
  bars.moveTo(r.left(), r.bottom());
  const double w = r.width() / double(counts_.size());
  for (std::size_t b = 0; b < counts_.size(); ++b) {
    const double h = top > 0 ? std::log10(1.0 + double(counts_[b])) / top * r.height() : 0;
    bars.lineTo(r.left() + double(b) * w, r.bottom() - h);
    bars.lineTo(r.left() + double(b + 1) * w, r.bottom() - h);
  }
  bars.lineTo(r.right(), r.bottom());
  bars.closeSubpath();
  painter.fillPath(bars, QColor(150, 160, 180));

  painter.setPen(QPen(QColor(242, 142, 43), 2));
  painter.drawLine(QPointF(tx, r.top()), QPointF(tx, r.bottom()));
  painter.setPen(QColor(200, 200, 200));
  const QRectF labels(r.left(), r.bottom() + 1, r.width(), height() - r.bottom() - 1);
  painter.drawText(labels, Qt::AlignLeft | Qt::AlignVCenter, QString::number(loHu_));
  painter.drawText(labels, Qt::AlignRight | Qt::AlignVCenter, QString::number(hiHu_));
  painter.setPen(QColor(242, 142, 43));
  painter.drawText(labels, Qt::AlignHCenter | Qt::AlignVCenter,
                   tr("threshold %1 HU").arg(t, 0, 'f', 0));
}

void HuHistogram::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || counts_.empty()) return;
  dragging_ = true;
  setThresholdAt(event->position().x());
  event->accept();
}

void HuHistogram::mouseMoveEvent(QMouseEvent* event) {
  if (counts_.empty()) return;
  if (dragging_) {
    setThresholdAt(event->position().x());
    event->accept();
    return;
  }
  const bool near = std::abs(event->position().x() - xOf(threshold())) < 6;
  setCursor(near ? Qt::SizeHorCursor : Qt::PointingHandCursor);
}

void HuHistogram::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) dragging_ = false;
}

}  // namespace fm::ui
