#include "ui/SeriesChooser.h"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace fm::ui {
namespace {

QTableWidgetItem* readOnly(const QString& text) {
  auto* item = new QTableWidgetItem(text);
  item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
  item->setToolTip(text);
  return item;
}

}  // namespace

SeriesChooser::SeriesChooser(const QString& folder, std::vector<DicomSeries> series,
                             QWidget* parent)
    : QDialog(parent), series_(std::move(series)), table_(new QTableWidget(this)) {
  setWindowTitle(tr("Choose a DICOM series"));
  auto* layout = new QVBoxLayout(this);
  auto* intro = new QLabel(tr("<b>%1</b> holds %2 series. Choose the CT series to mesh:")
                               .arg(folder.toHtmlEscaped())
                               .arg(series_.size()),
                           this);
  intro->setWordWrap(true);
  layout->addWidget(intro);

  table_->setColumnCount(ColumnCount);
  table_->setHorizontalHeaderLabels(
      {tr("Series UID"), tr("Description"), tr("Modality"), tr("Slices")});
  table_->setRowCount(int(series_.size()));
  for (int row = 0; row < table_->rowCount(); ++row) {
    const DicomSeries& s = series_[std::size_t(row)];
    table_->setItem(row, Uid, readOnly(QString::fromStdString(s.uid)));
    table_->setItem(row, Description, readOnly(QString::fromStdString(s.description)));
    table_->setItem(row, Modality, readOnly(QString::fromStdString(s.modality)));
    auto* slices = readOnly(QString::number(s.files.size()));
    slices->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    table_->setItem(row, Slices, slices);
  }
  table_->verticalHeader()->hide();
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  // UIDs are long and alike (their tails differ): the description and the count are what tell
  // series apart, so the UID is elided in the middle and the description takes the room left.
  table_->setWordWrap(false);
  table_->setTextElideMode(Qt::ElideMiddle);
  table_->horizontalHeader()->setSectionResizeMode(Uid, QHeaderView::Interactive);
  table_->setColumnWidth(Uid, 240);
  table_->horizontalHeader()->setSectionResizeMode(Description, QHeaderView::Stretch);
  table_->setMinimumWidth(560);
  layout->addWidget(table_, 1);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Open | QDialogButtonBox::Cancel, this);
  QPushButton* open = buttons->button(QDialogButtonBox::Open);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(table_, &QTableWidget::cellDoubleClicked, this, [this] { accept(); });
  connect(table_, &QTableWidget::itemSelectionChanged, this,
          [this, open] { open->setEnabled(!chosenUid().isEmpty()); });
  layout->addWidget(buttons);
  selectRow(largestRow());
}

int SeriesChooser::largestRow() const {
  const auto largest = std::max_element(
      series_.begin(), series_.end(),
      [](const auto& a, const auto& b) { return a.files.size() < b.files.size(); });
  return largest == series_.end() ? -1 : int(largest - series_.begin());
}

void SeriesChooser::selectRow(int row) {
  if (row < 0 || row >= table_->rowCount()) return;
  table_->selectRow(row);
  table_->setCurrentCell(row, Uid);
}

QString SeriesChooser::chosenUid() const {
  const auto rows = table_->selectionModel()->selectedRows();
  if (rows.isEmpty()) return {};
  return QString::fromStdString(series_[std::size_t(rows.front().row())].uid);
}

}  // namespace fm::ui
