#include "ui/Document.h"

#include <array>
#include <cmath>

namespace fm::ui {

QColor paletteColor(std::size_t i) {
  // Tableau's 10 colours, then golden-ratio hues: neighbours stay distinguishable.
  static constexpr std::array<unsigned, 10> kTab10 = {0x4e79a7, 0xf28e2b, 0xe15759, 0x76b7b2,
                                                      0x59a14f, 0xedc948, 0xb07aa1, 0xff9da7,
                                                      0x9c755f, 0xbab0ac};
  if (i < kTab10.size()) return QColor::fromRgb(kTab10[i]);
  const double hue = std::fmod(0.13 + 0.618033988749895 * double(i), 1.0);
  return QColor::fromHsvF(float(hue), 0.55f, 0.92f);
}

Document::Document(QObject* parent) : QObject(parent) {}

void Document::setPieceVisible(std::size_t piece, bool visible) {
  if (piece >= styles_.size() || styles_[piece].visible == visible) return;
  styles_[piece].visible = visible;
  emit styleChanged(piece);
}

void Document::setPieceColor(std::size_t piece, const QColor& color) {
  if (piece >= styles_.size() || styles_[piece].color == color) return;
  styles_[piece].color = color;
  emit styleChanged(piece);
}

void Document::setCurrentPiece(int piece) {
  if (piece == currentPiece_) return;
  currentPiece_ = piece;
  emit currentPieceChanged(piece);
}

void Document::beginRun() {
  busy_ = true;
  emit busyChanged(true);
}

void Document::endRun(bool succeeded, bool newStudy) {
  busy_ = false;
  if (newStudy) {
    hasResults_ = false;
    emit studyChanged();
  }
  if (succeeded) {
    hasResults_ = true;
    // Styles survive a re-run when the pieces are the same count; a new study starts fresh.
    const std::size_t n = pipeline_.pieces().size();
    if (newStudy || styles_.size() != n) {
      styles_.assign(n, {});
      for (std::size_t i = 0; i < n; ++i) styles_[i].color = paletteColor(i);
    }
    if (currentPiece_ < 0 || std::size_t(currentPiece_) >= n) currentPiece_ = n > 0 ? 0 : -1;
  }
  emit busyChanged(false);
  if (succeeded) emit resultsChanged();
}

void Document::setInputNames(const QString& input, const QString& labels, const QString& series) {
  input_ = input;
  labelsPath_ = labels;
  seriesUid_ = series;
}

}  // namespace fm::ui
