#pragma once
/// @file TuningPanel.h
/// The tuning panel, generated from the Parameters table (core/pipeline/Parameters.h): one group
/// per stage, one editor per parameter with its label, unit, range and help. Edits go through the
/// controller, which re-runs only the stages a change affects.
#include "ui/Controller.h"

#include <QWidget>

#include <functional>
#include <vector>

namespace fm::ui {

class TuningPanel : public QWidget {
  Q_OBJECT

 public:
  explicit TuningPanel(Controller& controller, QWidget* parent = nullptr);

 private:
  /// Shows the controller's options in every editor (after a workspace restore).
  void refresh();

  Controller& controller_;
  std::vector<std::function<void()>> refreshers_;
  bool refreshing_ = false;
};

}  // namespace fm::ui
