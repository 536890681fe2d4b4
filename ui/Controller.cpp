#include "ui/Controller.h"

#include "core/geometry/Error.h"
#include "core/pipeline/Parameters.h"
#include "core/pipeline/StudySource.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>

namespace fm::ui {

Controller::Controller(Document& document, QObject* parent)
    : QObject(parent), document_(document), options_(document.pipeline().options()) {
  debounce_.setSingleShot(true);
  debounce_.setInterval(400);
  connect(&debounce_, &QTimer::timeout, this, [this] { request({}); });
}

Controller::~Controller() {
  if (worker_) {
    cancel_ = true;
    worker_->wait();
  }
}

void Controller::open(const QString& input, const QString& labels, const QString& series) {
  debounce_.stop();
  request(Job{Input{input, labels, series}});
}

void Controller::setParameter(const std::string& key, double value) {
  const Parameter* p = findParameter(key);
  if (!p) throw InputError("unknown parameter '" + key + "'");
  fm::setParameter(options_, *p, value);
  emit optionsChanged();
  if (!document_.input().isEmpty() || worker_) debounce_.start();
}

void Controller::setOptions(const PipelineOptions& options) {
  options_ = options;
  emit optionsChanged();
  if (!document_.input().isEmpty() || worker_) request({});
}

void Controller::runNow() {
  if (debounce_.isActive()) {
    debounce_.stop();
    request({});
  }
}

void Controller::cancel() {
  debounce_.stop();
  pending_.reset();
  cancel_ = true;
}

bool Controller::waitForIdle(int msecs) {
  QElapsedTimer timer;
  timer.start();
  while ((worker_ || pending_ || debounce_.isActive()) && timer.elapsed() < msecs)
    QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
  return !worker_ && !pending_ && !debounce_.isActive();
}

void Controller::request(Job job) {
  // A newer request replaces an older pending one, but a pending new study stays a new study.
  if (pending_ && pending_->open && !job.open) job.open = pending_->open;
  pending_ = std::move(job);
  if (worker_) {
    cancel_ = true;  // finished() starts the pending job
    return;
  }
  startNext();
}

void Controller::startNext() {
  if (!pending_) return;
  Job job = std::move(*pending_);
  pending_.reset();
  cancel_ = false;
  jobOpened_ = job.open.has_value();
  jobSucceeded_ = jobCancelled_ = jobStudySet_ = false;
  jobError_.clear();
  previousInput_ = {document_.input(), document_.labelsPath(), document_.seriesUid()};
  if (job.open) document_.setInputNames(job.open->input, job.open->labels, job.open->series);
  if (document_.input().isEmpty()) return;
  document_.beginRun();

  Pipeline& pipeline = document_.pipeline();
  const PipelineOptions options = options_;
  Document* doc = &document_;
  worker_ = QThread::create([this, job, options, &pipeline, doc] {
    try {
      if (job.open) {
        emit doc->progress(tr("loading"), 0, 0);
        LoadOptions load;
        if (!job.open->series.isEmpty()) load.seriesUid = job.open->series.toStdString();
        const StudySource source = openStudy(job.open->input.toStdString(), load);
        LabelImage::Pointer labels;
        if (!job.open->labels.isEmpty())
          labels = loadLabelMap(job.open->labels.toStdString(), source.study.ct.GetPointer());
        pipeline.setStudy(source.study, labels);
        jobStudySet_ = true;
      }
      pipeline.setOptions(options);
      pipeline.run(
          [doc](const ProgressReport& r) {
            emit doc->progress(QString::fromUtf8(toString(r.stage)), int(r.done), int(r.total));
          },
          &cancel_);
      jobSucceeded_ = true;
    } catch (const Cancelled&) {
      jobCancelled_ = true;
    } catch (const std::exception& e) {
      jobError_ = QString::fromUtf8(e.what());
    }
  });
  connect(worker_, &QThread::finished, this, &Controller::finished);
  worker_->start();
}

void Controller::finished() {
  worker_->deleteLater();
  worker_ = nullptr;
  const QString input = document_.input();
  // A study that could not be read leaves the previous one open.
  if (jobOpened_ && !jobStudySet_)
    document_.setInputNames(previousInput_.input, previousInput_.labels, previousInput_.series);
  document_.endRun(jobSucceeded_, jobStudySet_);
  if (!jobError_.isEmpty() && !pending_) {
    const QString title = jobOpened_ ? tr("Cannot open %1").arg(input) : tr("The pipeline stopped");
    emit document_.failed(title,
                          jobError_ + tr("\n\nThe previous results stay on screen. "
                                         "Change the input or the parameter and try again."));
  }
  startNext();
}

}  // namespace fm::ui
