#include "ui/Autosave.h"

#include "core/geometry/AtomicFile.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QStandardPaths>

#include <signal.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <exception>

namespace fm::ui {
namespace {

bool processRuns(qint64 pid) {
  // Signal 0 checks only whether the process exists (EPERM: it does, owned by someone else).
  return ::kill(pid_t(pid), 0) == 0 || errno == EPERM;
}

}  // namespace

Autosave::Autosave(std::function<std::optional<Workspace>()> snapshot, QObject* parent)
    : QObject(parent),
      snapshot_(std::move(snapshot)),
      path_(folder() + QString("/autosave-%1.json").arg(QCoreApplication::applicationPid())) {
  bool ok = false;
  const int seconds = qEnvironmentVariableIntValue("FRAGMESH_AUTOSAVE_SECONDS", &ok);
  setIntervalSeconds(ok && seconds > 0 ? seconds : kDefaultSeconds);
  connect(&timer_, &QTimer::timeout, this, &Autosave::saveNow);
  timer_.start();
}

Autosave::~Autosave() {
  QFile::remove(path_);
}

void Autosave::setIntervalSeconds(int seconds) {
  timer_.setInterval(std::max(1, seconds) * 1000);
}

bool Autosave::saveNow() {
  const std::optional<Workspace> w = snapshot_();
  if (!w) return false;
  const std::string text = workspaceJson(*w);
  if (text == written_) return false;
  try {
    QDir().mkpath(folder());
    writeFileAtomically(path_.toStdString(), text);
  } catch (const std::exception& e) {
    if (!warned_) std::fprintf(stderr, "fragmesh: autosave failed: %s\n", e.what());
    warned_ = true;
    return false;
  }
  written_ = text;
  warned_ = false;
  return true;
}

QString Autosave::folder() {
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/autosave";
}

QStringList Autosave::orphans() {
  static const QRegularExpression name("^autosave-(\\d+)\\.json$");
  QStringList out;
  const QFileInfoList files =
      QDir(folder()).entryInfoList({"autosave-*.json"}, QDir::Files, QDir::Time);
  for (const QFileInfo& f : files) {
    const auto match = name.match(f.fileName());
    if (!match.hasMatch()) continue;
    const qint64 pid = match.captured(1).toLongLong();
    if (pid != QCoreApplication::applicationPid() && !processRuns(pid))
      out.append(f.absoluteFilePath());
  }
  return out;
}

}  // namespace fm::ui
