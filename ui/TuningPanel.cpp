#include "ui/TuningPanel.h"

#include "core/pipeline/Parameters.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QVBoxLayout>

#include <cmath>
#include <map>

namespace fm::ui {

TuningPanel::TuningPanel(Controller& controller, QWidget* parent)
    : QWidget(parent), controller_(controller) {
  auto* outer = new QVBoxLayout(this);
  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  auto* content = new QWidget;
  auto* layout = new QVBoxLayout(content);
  std::map<Stage, QFormLayout*> groups;

  for (const Parameter& p : parameters()) {
    QFormLayout*& form = groups[p.stage];
    if (!form) {
      QString title = QString::fromUtf8(toString(p.stage));
      title[0] = title[0].toUpper();
      auto* box = new QGroupBox(title, content);
      form = new QFormLayout(box);
      layout->addWidget(box);
    }
    const std::string key(p.key);
    const QString unit = p.unit.empty()
                             ? QString()
                             : " " + QString::fromUtf8(p.unit.data(), qsizetype(p.unit.size()));
    auto apply = [this, key](double value) {
      if (refreshing_) return;
      try {
        controller_.setParameter(key, value);
      } catch (const std::exception& e) {
        QMessageBox::warning(this, tr("Invalid value"), QString::fromUtf8(e.what()));
      }
    };
    QWidget* editor = nullptr;
    const Parameter* param = &p;
    if (p.kind == ParameterKind::Flag) {
      auto* box = new QCheckBox(content);
      connect(box, &QCheckBox::toggled, this, [apply](bool on) { apply(on ? 1.0 : 0.0); });
      refreshers_.push_back(
          [this, box, param] { box->setChecked(param->get(controller_.options()) != 0); });
      editor = box;
    } else if (p.kind == ParameterKind::Integer) {
      auto* box = new QSpinBox(content);
      box->setRange(int(std::max(p.min, -2e9)), int(std::min(p.max, 2e9)));
      box->setSingleStep(int(std::max(1.0, p.step)));
      box->setSuffix(unit);
      connect(box, &QSpinBox::valueChanged, this, [apply](int v) { apply(double(v)); });
      refreshers_.push_back(
          [this, box, param] { box->setValue(int(param->get(controller_.options()))); });
      editor = box;
    } else {
      auto* box = new QDoubleSpinBox(content);
      box->setDecimals(p.step < 0.1 ? 3 : 2);
      box->setRange(p.min, p.max);
      box->setSingleStep(p.step);
      box->setSuffix(unit);
      // Typing "1.5" must not re-run at "1" and "1.": only finished edits and arrow steps count.
      box->setKeyboardTracking(false);
      connect(box, &QDoubleSpinBox::valueChanged, this, [apply](double v) { apply(v); });
      refreshers_.push_back(
          [this, box, param] { box->setValue(param->get(controller_.options())); });
      editor = box;
    }
    // Spin boxes size themselves for their widest value (1e7 mm³); the dock is narrower.
    editor->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    editor->setMinimumWidth(90);
    editor->setObjectName(QString::fromUtf8(p.key.data(), qsizetype(p.key.size())));
    const QString help = QString::fromUtf8(p.help.data(), qsizetype(p.help.size()));
    editor->setToolTip(help);
    auto* label = new QLabel(QString::fromUtf8(p.label.data(), qsizetype(p.label.size())), content);
    label->setToolTip(help);
    form->addRow(label, editor);
  }
  layout->addStretch();
  scroll->setWidget(content);
  outer->addWidget(scroll);
  auto* run = new QPushButton(tr("Re-run now"), this);
  connect(run, &QPushButton::clicked, &controller_, &Controller::runNow);
  outer->addWidget(run);
  refresh();
  connect(&controller_, &Controller::optionsChanged, this, &TuningPanel::refresh);
}

void TuningPanel::refresh() {
  refreshing_ = true;
  for (auto& r : refreshers_) r();
  refreshing_ = false;
}

}  // namespace fm::ui
