#pragma once
/// @file LayerPanel.h
/// The 3D view's controls: which layers show, the cone level, the sewing replay (step slider,
/// back, forward, play), picking's isolation and level of detail, and the marching-cubes
/// comparison table.
#include "ui/MeshView.h"

#include <QTimer>
#include <QWidget>

#include <array>

class QCheckBox;
class QLabel;
class QSlider;
class QTableWidget;

namespace fm::ui {

class LayerPanel : public QWidget {
  Q_OBJECT

 public:
  LayerPanel(MeshView& view, QWidget* parent = nullptr);

  QSlider* stepSlider() const { return step_; }
  QSlider* levelSlider() const { return level_; }
  QCheckBox* layerBox(Layer layer) const { return layerBoxes_[std::size_t(layer)]; }
  /// Updates every control from the view (after a run, a pick, a workspace restore).
  void refresh();

 private:
  void refreshMcTable();

  MeshView& view_;
  std::array<QCheckBox*, kLayerCount> layerBoxes_{};
  QSlider* level_;
  QLabel* levelLabel_;
  QSlider* step_;
  QLabel* stepLabel_;
  QTimer play_;
  QCheckBox* isolate_;
  QSlider* lod_;
  QLabel* selectionLabel_;
  QCheckBox* beside_;
  QTableWidget* mcTable_;
  bool refreshing_ = false;
};

}  // namespace fm::ui
