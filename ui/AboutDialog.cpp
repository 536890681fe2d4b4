#include "ui/AboutDialog.h"

#include <QClipboard>
#include <QDialogButtonBox>
#include <QFontDatabase>
#include <QGuiApplication>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace fm::ui {

AboutDialog::AboutDialog(const QString& versionText, QWidget* parent)
    : QDialog(parent),
      description_(tr("FragMesh turns CT scans of fractured bones into one compact closed "
                      "triangle mesh per fragment (contours → tetra-tree → patches → "
                      "hierarchical sewing). Its vertices are exactly the CT contour points.")),
      versions_(new QPlainTextEdit(this)) {
  setWindowTitle(tr("About FragMesh"));
  auto* layout = new QVBoxLayout(this);
  auto* description = new QLabel(description_, this);
  description->setWordWrap(true);
  versions_->setReadOnly(true);
  versions_->setPlainText(versionText);
  versions_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  // Tall enough for the version lines without a scroll bar.
  const int lines = int(versionText.count('\n')) + 2;
  versions_->setMinimumHeight(lines * versions_->fontMetrics().lineSpacing() + 12);
  versions_->setMinimumWidth(versions_->fontMetrics().horizontalAdvance(QString(48, 'x')));
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  // A bug report should name the exact build: one click puts it on the clipboard.
  QPushButton* copy = buttons->addButton(tr("Copy versions"), QDialogButtonBox::ActionRole);
  connect(copy, &QPushButton::clicked, this,
          [this] { QGuiApplication::clipboard()->setText(versions_->toPlainText()); });
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(description);
  layout->addWidget(versions_);
  layout->addWidget(buttons);
}

QString AboutDialog::text() const {
  return description_ + "\n" + versions_->toPlainText();
}

}  // namespace fm::ui
