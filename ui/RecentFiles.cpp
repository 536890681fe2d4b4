#include "ui/RecentFiles.h"

#include <QDir>
#include <QFileInfo>
#include <QSettings>

#include <memory>

namespace fm::ui {
namespace {

constexpr const char* kKey = "recentFiles";

/// QSettings can be neither copied nor moved.
std::unique_ptr<QSettings> viewerSettings() {
  return std::make_unique<QSettings>(QSettings::NativeFormat, QSettings::UserScope, "FragMesh",
                                     "viewer");
}

}  // namespace

QStringList pushRecentFile(QStringList list, const QString& path, int max) {
  // A DICOM folder given as "dir/" and "dir" is one study.
  const QString absolute = QDir::cleanPath(QFileInfo(path).absoluteFilePath());
  list.removeAll(absolute);
  list.prepend(absolute);
  while (list.size() > max) list.removeLast();
  return list;
}

QStringList existingFiles(const QStringList& list) {
  QStringList out;
  for (const QString& path : list)
    if (QFileInfo::exists(path)) out.append(path);
  return out;
}

QStringList recentFiles() {
  const auto s = viewerSettings();
  const QStringList stored = s->value(kKey).toStringList();
  const QStringList existing = existingFiles(stored);
  if (existing.size() != stored.size()) s->setValue(kKey, existing);
  return existing;
}

void addRecentFile(const QString& path) {
  if (path.isEmpty() || path.startsWith("phantom:")) return;
  const auto s = viewerSettings();
  s->setValue(kKey, pushRecentFile(s->value(kKey).toStringList(), path));
}

void clearRecentFiles() {
  viewerSettings()->remove(kKey);
}

}  // namespace fm::ui
