#pragma once
/// @file SeriesChooser.h
/// The dialog shown when a DICOM folder holds several series: one row per series (UID,
/// description, modality, slice count), the largest preselected, since a CT study's thin-slice
/// series is the one to mesh and scouts or dose reports hold a few images only.
#include "core/imaging/ImageIO.h"

#include <QDialog>

#include <vector>

class QTableWidget;

namespace fm::ui {

class SeriesChooser : public QDialog {
  Q_OBJECT

 public:
  enum Column { Uid, Description, Modality, Slices, ColumnCount };

  /// @p series: what listDicomSeries() found in @p folder (any order).
  SeriesChooser(const QString& folder, std::vector<DicomSeries> series, QWidget* parent = nullptr);

  QTableWidget* table() const { return table_; }
  /// The row of the series with the most slices (the first of them on a tie).
  int largestRow() const;
  void selectRow(int row);
  /// The UID of the selected series (empty when none is selected).
  QString chosenUid() const;

 private:
  std::vector<DicomSeries> series_;
  QTableWidget* table_;
};

}  // namespace fm::ui
