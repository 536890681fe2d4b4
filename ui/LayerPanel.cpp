#include "ui/LayerPanel.h"

#include "core/pipeline/Pipeline.h"

#include <QCheckBox>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QTableWidget>
#include <QVBoxLayout>

namespace fm::ui {

LayerPanel::LayerPanel(MeshView& view, QWidget* parent) : QWidget(parent), view_(view) {
  auto* layout = new QVBoxLayout(this);

  auto* layers = new QGroupBox(tr("Layers"), this);
  auto* layersLayout = new QVBoxLayout(layers);
  for (std::size_t i = 0; i < kLayerCount; ++i) {
    const Layer layer = Layer(i);
    QString name = QString::fromUtf8(toString(layer));
    name[0] = name[0].toUpper();
    auto* box = new QCheckBox(name, layers);
    box->setChecked(view_.layerVisible(layer));
    connect(box, &QCheckBox::toggled, this, [this, layer](bool on) {
      if (refreshing_) return;
      view_.setLayerVisible(layer, on);
      if (layer == Layer::MarchingCubes) refreshMcTable();
    });
    layerBoxes_[i] = box;
    layersLayout->addWidget(box);
  }
  layout->addWidget(layers);

  auto* cones = new QGroupBox(tr("Tetra-cones"), this);
  auto* conesLayout = new QHBoxLayout(cones);
  level_ = new QSlider(Qt::Horizontal, cones);
  levelLabel_ = new QLabel(cones);
  conesLayout->addWidget(new QLabel(tr("Level"), cones));
  conesLayout->addWidget(level_);
  conesLayout->addWidget(levelLabel_);
  connect(level_, &QSlider::valueChanged, this, [this](int v) {
    if (refreshing_) return;
    view_.setConeLevel(v);
    levelLabel_->setText(QString::number(view_.coneLevel()));
  });
  layout->addWidget(cones);

  auto* replay = new QGroupBox(tr("Sewing replay"), this);
  auto* replayLayout = new QVBoxLayout(replay);
  step_ = new QSlider(Qt::Horizontal, replay);
  step_->setObjectName("sewingStep");
  stepLabel_ = new QLabel(replay);
  stepLabel_->setMinimumHeight(2 * stepLabel_->fontMetrics().height() + 4);
  auto* buttons = new QHBoxLayout;
  auto* back = new QPushButton(tr("◀"), replay);
  auto* play = new QPushButton(tr("Play"), replay);
  auto* forward = new QPushButton(tr("▶"), replay);
  back->setToolTip(tr("Previous step"));
  forward->setToolTip(tr("Next step"));
  play->setCheckable(true);
  for (auto* b : {back, play, forward}) buttons->addWidget(b);
  replayLayout->addWidget(step_);
  replayLayout->addLayout(buttons);
  replayLayout->addWidget(stepLabel_);
  connect(step_, &QSlider::valueChanged, this, [this](int v) {
    if (refreshing_) return;
    if (!view_.layerVisible(Layer::Sewing))
      layerBoxes_[std::size_t(Layer::Sewing)]->setChecked(true);
    view_.setSewingStep(v);
  });
  connect(back, &QPushButton::clicked, this, [this] { step_->setValue(step_->value() - 1); });
  connect(forward, &QPushButton::clicked, this, [this] { step_->setValue(step_->value() + 1); });
  play_.setInterval(60);
  connect(play, &QPushButton::toggled, this, [this](bool on) {
    if (on && step_->value() >= step_->maximum()) step_->setValue(0);
    on ? play_.start() : play_.stop();
  });
  connect(&play_, &QTimer::timeout, this, [this, play] {
    if (step_->value() >= step_->maximum()) return play->setChecked(false);
    step_->setValue(step_->value() + 1);
  });
  connect(&view_, &MeshView::replayChanged, this, &LayerPanel::refresh);
  layout->addWidget(replay);

  auto* pick = new QGroupBox(tr("Picking (click the mesh)"), this);
  auto* pickLayout = new QVBoxLayout(pick);
  selectionLabel_ = new QLabel(tr("no cone picked"), pick);
  selectionLabel_->setWordWrap(true);
  isolate_ = new QCheckBox(tr("Isolate the picked cone"), pick);
  lod_ = new QSlider(Qt::Horizontal, pick);
  lod_->setRange(0, 12);
  lod_->setToolTip(tr("Widen the selection this many levels up the tetra-tree"));
  auto* lodRow = new QHBoxLayout;
  lodRow->addWidget(new QLabel(tr("LOD"), pick));
  lodRow->addWidget(lod_);
  pickLayout->addWidget(selectionLabel_);
  pickLayout->addWidget(isolate_);
  pickLayout->addLayout(lodRow);
  connect(isolate_, &QCheckBox::toggled, this, [this](bool on) {
    if (!refreshing_) view_.setIsolate(on);
  });
  connect(lod_, &QSlider::valueChanged, this, [this](int v) {
    if (!refreshing_) view_.setLod(v);
  });
  connect(&view_, &MeshView::selectionChanged, this, &LayerPanel::refresh);
  layout->addWidget(pick);

  auto* mc = new QGroupBox(tr("Marching cubes (current fragment)"), this);
  auto* mcLayout = new QVBoxLayout(mc);
  beside_ = new QCheckBox(tr("Beside ours (else over it)"), mc);
  beside_->setChecked(true);
  connect(beside_, &QCheckBox::toggled, this, [this](bool on) { view_.setMcBeside(on); });
  mcTable_ = new QTableWidget(4, 2, mc);
  mcTable_->setHorizontalHeaderLabels({tr("FragMesh"), tr("Marching cubes")});
  mcTable_->setVerticalHeaderLabels(
      {tr("Triangles"), tr("Vertices"), tr("Volume cm³"), tr("MC s")});
  mcTable_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  mcTable_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  mcTable_->setMaximumHeight(140);
  mcLayout->addWidget(beside_);
  mcLayout->addWidget(mcTable_);
  connect(&view_, &MeshView::mcChanged, this, &LayerPanel::refreshMcTable);
  layout->addWidget(mc);
  layout->addStretch();
  refresh();
}

void LayerPanel::refresh() {
  refreshing_ = true;
  for (std::size_t i = 0; i < kLayerCount; ++i)
    layerBoxes_[i]->setChecked(view_.layerVisible(Layer(i)));
  level_->setRange(1, std::max(1, view_.maxConeLevel()));
  level_->setValue(view_.coneLevel());
  levelLabel_->setText(QString::number(view_.coneLevel()));
  const int steps = view_.sewingStepCount();
  step_->setRange(0, std::max(0, steps - 1));
  step_->setValue(std::max(0, view_.sewingStep()));
  stepLabel_->setText(steps == 0 ? tr("no sewing steps")
                                 : tr("step %1 / %2: %4\n%3 triangles shown")
                                       .arg(view_.sewingStep() + 1)
                                       .arg(steps)
                                       .arg(view_.replayTriangles())
                                       .arg(view_.replayStepKind()));
  isolate_->setChecked(view_.isolate());
  lod_->setValue(view_.lod());
  const auto& sel = view_.selection();
  selectionLabel_->setText(sel ? tr("fragment row %1, leaf %2 → cone %3: %4 triangles")
                                     .arg(sel->piece + 1)
                                     .arg(sel->leaf)
                                     .arg(view_.selectedNode())
                                     .arg(view_.isolated().size())
                               : tr("no cone picked"));
  refreshing_ = false;
}

void LayerPanel::refreshMcTable() {
  if (!view_.layerVisible(Layer::MarchingCubes)) return;
  const auto n = view_.mcNumbers();
  auto set = [this](int row, int column, const QString& text) {
    mcTable_->setItem(row, column, new QTableWidgetItem(text));
  };
  if (!n) {
    if (view_.mcPending())
      for (int row = 0; row < mcTable_->rowCount(); ++row) set(row, 1, tr("computing…"));
    return;
  }
  set(0, 0, QString::number(n->oursTriangles));
  set(0, 1, QString::number(n->mcTriangles));
  set(1, 0, QString::number(n->oursVertices));
  set(1, 1, QString::number(n->mcVertices));
  set(2, 0, QString::number(n->oursVolumeMm3 / 1000, 'f', 2));
  set(2, 1, QString::number(n->mcVolumeMm3 / 1000, 'f', 2));
  set(3, 0, QString("–"));
  set(3, 1, QString::number(n->mcSeconds, 'f', 3));
}

}  // namespace fm::ui
