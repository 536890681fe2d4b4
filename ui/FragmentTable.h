#pragma once
/// @file FragmentTable.h
/// The fragment list: one row per meshed piece with its visibility, colour, voxels, triangles
/// and whether its mesh is closed and manifold. Selecting a row makes it the current piece.
#include "ui/Document.h"

#include <QTableWidget>

namespace fm::ui {

class FragmentTable : public QTableWidget {
  Q_OBJECT

 public:
  enum Column { Visible, Color, Label, Piece, Voxels, Triangles, Closed, Manifold, ColumnCount };
  explicit FragmentTable(Document& document, QWidget* parent = nullptr);

 private:
  void rebuild();

  Document& document_;
  bool filling_ = false;
};

}  // namespace fm::ui
