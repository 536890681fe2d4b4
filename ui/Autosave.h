#pragma once
/// @file Autosave.h
/// Crash recovery for the viewer (issue 8): every few seconds, when the session changed, its
/// workspace is written atomically to <AppDataLocation>/autosave/autosave-<pid>.json. A clean
/// exit removes the file; one whose process is gone was left by a crash, and the next start
/// offers to restore it (MainWindow::offerRecovery).
#include "ui/Workspace.h"

#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>

#include <functional>
#include <optional>
#include <string>

namespace fm::ui {

class Autosave : public QObject {
  Q_OBJECT

 public:
  /// @p snapshot: the session's workspace now, or nullopt when there is nothing to save.
  /// The interval is FRAGMESH_AUTOSAVE_SECONDS when set, else kDefaultSeconds.
  explicit Autosave(std::function<std::optional<Workspace>()> snapshot, QObject* parent = nullptr);
  /// A clean exit: this session's autosave is no longer needed.
  ~Autosave() override;

  static constexpr int kDefaultSeconds = 30;
  void setIntervalSeconds(int seconds);
  int intervalSeconds() const { return timer_.interval() / 1000; }

  /// Writes the snapshot when it differs from what was last written. Returns whether it wrote.
  /// A failed write (disk full) is reported once on stderr and retried at the next tick.
  bool saveNow();
  /// This session's file.
  const QString& path() const { return path_; }

  /// Where every session's autosave lives.
  static QString folder();
  /// Autosaves left by sessions that are no longer running, newest first.
  static QStringList orphans();

 private:
  std::function<std::optional<Workspace>()> snapshot_;
  QTimer timer_;
  QString path_;
  std::string written_;
  bool warned_ = false;
};

}  // namespace fm::ui
