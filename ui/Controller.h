#pragma once
/// @file Controller.h
/// The one place user actions change the document: opening a study, editing a parameter,
/// cancelling. Loading and the pipeline run in a worker thread, so the GUI never blocks; a
/// request made during a run cancels it and runs next.
#include "core/pipeline/PipelineOptions.h"
#include "ui/Document.h"

#include <QObject>
#include <QTimer>

#include <atomic>
#include <functional>
#include <optional>
#include <string>

class QThread;

namespace fm::ui {

class Controller : public QObject {
  Q_OBJECT

 public:
  explicit Controller(Document& document, QObject* parent = nullptr);
  ~Controller() override;

  Document& document() { return document_; }

  /// Opens @p input (a DICOM folder, a volume file or "phantom:KIND") with an optional label map,
  /// then runs the pipeline with the current options. @p series picks a DICOM folder's series by
  /// UID (empty: the largest).
  void open(const QString& input, const QString& labels = {}, const QString& series = {});
  /// Sets a parameter of the Parameters table by key; the re-run starts after a short pause so
  /// that dragging a spin box re-runs once, and re-runs only the stages after it.
  /// @throws InputError for an unknown key or a value out of range
  void setParameter(const std::string& key, double value);
  /// The options the next run uses (what the tuning panel shows).
  const PipelineOptions& options() const { return options_; }
  /// Replaces all options at once (workspace restore) and re-runs.
  void setOptions(const PipelineOptions& options);
  /// Starts a pending debounced re-run now (tests; the panel's "Run" button).
  void runNow();
  /// Asks the running job to stop between stages.
  void cancel();
  /// Blocks (processing events) until no job runs or is pending, or @p msecs passed. For tests and
  /// the command line's screenshot mode; the GUI itself never waits.
  bool waitForIdle(int msecs = 120000);

 signals:
  void optionsChanged();

 private:
  struct Input {
    QString input, labels, series;
  };
  struct Job {
    std::optional<Input> open;  ///< set when the job opens a new study
  };
  void request(Job job);
  void startNext();
  void finished();

  Document& document_;
  PipelineOptions options_;
  QTimer debounce_;
  QThread* worker_ = nullptr;
  std::atomic<bool> cancel_{false};
  std::optional<Job> pending_;
  // Results of the job in flight, written by the worker, read after it finished.
  bool jobOpened_ = false;
  bool jobSucceeded_ = false;
  bool jobCancelled_ = false;
  bool jobStudySet_ = false;
  Input previousInput_;
  QString jobError_;
};

}  // namespace fm::ui
