#pragma once
/// @file RecentFiles.h
/// File ▸ Open Recent: the last studies opened (DICOM folders and volume files, most recent
/// first, at most kMaxRecentFiles), kept in the user's settings (~/.config/FragMesh/viewer.conf).
/// Studies that no longer exist are dropped when the list is read.
#include <QString>
#include <QStringList>

namespace fm::ui {

inline constexpr int kMaxRecentFiles = 10;

/// @p list with @p path moved (or added) to the front as an absolute path, no duplicates, at
/// most @p max entries.
QStringList pushRecentFile(QStringList list, const QString& path, int max = kMaxRecentFiles);

/// The entries of @p list that still exist on disk, in order.
QStringList existingFiles(const QStringList& list);

/// The stored list, missing studies removed (and the stored list updated when any was).
QStringList recentFiles();
/// Records @p path as the most recent study. "phantom:KIND" inputs are not files: ignored.
void addRecentFile(const QString& path);
void clearRecentFiles();

}  // namespace fm::ui
