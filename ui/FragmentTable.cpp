#include "ui/FragmentTable.h"

#include <QColorDialog>
#include <QHeaderView>
#include <QIcon>
#include <QPixmap>

namespace fm::ui {
namespace {

/// A swatch rather than a cell background: the selection highlight would hide a background.
QIcon swatch(const QColor& color) {
  QPixmap pixmap(28, 14);
  pixmap.fill(color);
  QIcon icon(pixmap);
  icon.addPixmap(pixmap, QIcon::Selected);  // untinted in the selected row
  return icon;
}

QTableWidgetItem* readOnly(const QString& text) {
  auto* item = new QTableWidgetItem(text);
  item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
  return item;
}

}  // namespace

FragmentTable::FragmentTable(Document& document, QWidget* parent)
    : QTableWidget(parent), document_(document) {
  setColumnCount(ColumnCount);
  setHorizontalHeaderLabels({tr("Show"), tr("Colour"), tr("Label"), tr("Piece"), tr("Voxels"),
                             tr("Triangles"), tr("Closed"), tr("Manifold")});
  verticalHeader()->hide();
  horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  setSelectionBehavior(QAbstractItemView::SelectRows);
  setSelectionMode(QAbstractItemView::SingleSelection);
  setToolTip(tr("Double-click a colour to change it; select a row to replay its sewing"));

  connect(&document_, &Document::resultsChanged, this, &FragmentTable::rebuild);
  connect(this, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
    if (filling_ || item->column() != Visible) return;
    document_.setPieceVisible(std::size_t(item->row()), item->checkState() == Qt::Checked);
  });
  connect(this, &QTableWidget::cellDoubleClicked, this, [this](int row, int column) {
    if (column != Color) return;
    const QColor c = QColorDialog::getColor(document_.style(std::size_t(row)).color, this);
    if (c.isValid()) document_.setPieceColor(std::size_t(row), c);
  });
  connect(&document_, &Document::styleChanged, this, [this](std::size_t piece) {
    if (int(piece) >= rowCount()) return;
    filling_ = true;
    item(int(piece), Color)->setIcon(swatch(document_.style(piece).color));
    filling_ = false;
  });
  connect(this, &QTableWidget::itemSelectionChanged, this, [this] {
    if (!filling_ && currentRow() >= 0) document_.setCurrentPiece(currentRow());
  });
}

void FragmentTable::rebuild() {
  filling_ = true;
  const auto& pieces = document_.pipeline().pieces();
  setRowCount(int(pieces.size()));
  for (int row = 0; row < int(pieces.size()); ++row) {
    const FragmentMesher& m = *pieces[std::size_t(row)];
    const PieceStyle& style = document_.style(std::size_t(row));
    auto* show = new QTableWidgetItem;
    show->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable | Qt::ItemIsSelectable);
    show->setCheckState(style.visible ? Qt::Checked : Qt::Unchecked);
    setItem(row, Visible, show);
    auto* color = readOnly({});
    color->setIcon(swatch(style.color));
    setItem(row, Color, color);
    setItem(row, Label, readOnly(QString::number(m.contours().label)));
    setItem(row, Piece, readOnly(QString::number(m.contours().piece)));
    setItem(row, Voxels, readOnly(QString::number(m.contours().voxels)));
    auto* triangles = readOnly(QString::number(m.sewing().soup.size()));
    if (m.sewing().counts.workLimitReached) {
      // The search was cut short: said where the mesh's size and checks are read.
      triangles->setText(triangles->text() + QString::fromUtf8(" \u26a0"));
      triangles->setToolTip(
          tr("The sewing stopped at its work limit (Sewing effort): a longer "
             "search may mend what a check finds; raise it, or set 0 for no "
             "limit"));
    }
    if (const std::string why =
            m.emptyMeshReason(document_.pipeline().options().contours.simplifyToleranceMm);
        !why.empty()) {
      // No surface to show or export: the row says why where its size is read.
      if (!m.sewing().counts.workLimitReached)
        triangles->setText(triangles->text() + QString::fromUtf8(" \u26a0"));
      const QString tip = tr("Not meshed: %1").arg(QString::fromStdString(why));
      triangles->setToolTip(triangles->toolTip().isEmpty() ? tip
                                                           : triangles->toolTip() + "\n\n" + tip);
    }
    setItem(row, Triangles, triangles);
    setItem(row, Closed, readOnly(m.report().closed ? tr("yes") : tr("no")));
    setItem(row, Manifold, readOnly(m.report().manifold ? tr("yes") : tr("no")));
  }
  if (document_.currentPiece() >= 0) selectRow(document_.currentPiece());
  filling_ = false;
}

}  // namespace fm::ui
