#pragma once
/// @file AboutDialog.h
/// Help ▸ About: what FragMesh is, and the build's version text (FragMesh's version and commit,
/// the Qt, VTK, ITK, OpenMesh and GDCM versions), selectable and copyable for a bug report.
#include <QDialog>

class QPlainTextEdit;

namespace fm::ui {

class AboutDialog : public QDialog {
  Q_OBJECT

 public:
  /// @p versionText: the multi-line text `fragmesh-cli --version` prints (fm::versionText).
  AboutDialog(const QString& versionText, QWidget* parent = nullptr);

  /// Everything the dialog shows, as plain text (tests).
  QString text() const;

 private:
  QString description_;
  QPlainTextEdit* versions_;
};

}  // namespace fm::ui
