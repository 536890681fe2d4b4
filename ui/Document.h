#pragma once
/// @file Document.h
/// The viewer's document model: the study's live Pipeline and what the user chose to look at
/// (fragment visibility and colours). Widgets observe its signals and redraw from it; they read
/// the pipeline only while the document is idle (no run in the worker thread), so whatever they
/// drew last stays on screen during a run and after a failed one.
#include "core/pipeline/Pipeline.h"

#include <QColor>
#include <QObject>
#include <QString>

#include <vector>

namespace fm::ui {

/// What the user sees of one fragment piece.
struct PieceStyle {
  bool visible = true;
  QColor color;
};

class Document : public QObject {
  Q_OBJECT

 public:
  explicit Document(QObject* parent = nullptr);

  /// Read only while !busy(): the worker thread owns it during a run.
  Pipeline& pipeline() { return pipeline_; }
  const Pipeline& pipeline() const { return pipeline_; }
  bool busy() const { return busy_; }
  /// True once a run has finished, until the next study: the pipeline's pieces are up to date.
  bool hasResults() const { return hasResults_; }

  /// The input as the user gave it (a path or "phantom:KIND") and the label map, if any.
  const QString& input() const { return input_; }
  const QString& labelsPath() const { return labelsPath_; }
  /// The DICOM series asked for (empty: the folder's largest, or not a DICOM folder).
  const QString& seriesUid() const { return seriesUid_; }

  const std::vector<PieceStyle>& styles() const { return styles_; }
  const PieceStyle& style(std::size_t piece) const { return styles_[piece]; }
  void setPieceVisible(std::size_t piece, bool visible);
  void setPieceColor(std::size_t piece, const QColor& color);
  /// The piece the sewing replay, picking and the MC table are about (-1: none).
  int currentPiece() const { return currentPiece_; }
  void setCurrentPiece(int piece);

  // Called by the Controller only.
  void beginRun();
  void endRun(bool succeeded, bool newStudy);
  void setInputNames(const QString& input, const QString& labels, const QString& series);

 signals:
  void busyChanged(bool busy);
  /// A different study is open (slice views reset their slice and window).
  void studyChanged();
  /// A run finished: every view redraws from the pipeline.
  void resultsChanged();
  void styleChanged(std::size_t piece);
  void currentPieceChanged(int piece);
  /// From the worker thread (queued to the receivers): @p stage is the stage's name.
  void progress(const QString& stage, int done, int total);
  /// A run or load failed; @p message says what to do.
  void failed(const QString& title, const QString& message);

 private:
  Pipeline pipeline_;
  bool busy_ = false;
  bool hasResults_ = false;
  QString input_;
  QString labelsPath_;
  QString seriesUid_;
  std::vector<PieceStyle> styles_;
  int currentPiece_ = -1;
};

/// A distinct colour for index @p i (fragments, cones), stable across runs.
QColor paletteColor(std::size_t i);

}  // namespace fm::ui
