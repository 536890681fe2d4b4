#include "ui/MainWindow.h"

#include "core/imaging/ImageIO.h"
#include "core/phantom/PhantomKind.h"
#include "ui/AboutDialog.h"
#include "ui/Autosave.h"
#include "ui/FragmentTable.h"
#include "ui/HuHistogram.h"
#include "ui/LayerPanel.h"
#include "ui/MeshExport.h"
#include "ui/MeshView.h"
#include "ui/RecentFiles.h"
#include "ui/SeriesChooser.h"
#include "ui/SliceView.h"
#include "ui/TuningPanel.h"
#include "ui/VtkWidget.h"
#include "ui/Workspace.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDateTime>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QElapsedTimer>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QRadioButton>
#include <QSlider>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <vtkCamera.h>
#include <vtkRenderer.h>

namespace fm::ui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("FragMesh"));
  controller_ = new Controller(document_, this);

  auto* splitter = new QSplitter(Qt::Horizontal, this);
  meshView_ = new MeshView(document_, splitter);
  sliceView_ = new SliceView(document_);
  splitter->addWidget(meshView_);
  splitter->addWidget(buildSlicePane());
  splitter->setStretchFactor(0, 3);
  splitter->setStretchFactor(1, 2);
  // Sizes set before the first show are rescaled from the widgets' hints; set them once shown.
  QTimer::singleShot(0, splitter, [splitter] { splitter->setSizes({640, 360}); });
  setCentralWidget(splitter);

  auto* left = new QDockWidget(tr("Study and fragments"), this);
  left->setObjectName("studyDock");
  auto* leftContent = new QWidget(left);
  auto* leftLayout = new QVBoxLayout(leftContent);
  studyInfo_ =
      new QLabel(tr("No study open. File ▸ Open, or Help ▸ Examples ▸ Patella."), leftContent);
  studyInfo_->setWordWrap(true);
  studyInfo_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  fragments_ = new FragmentTable(document_, leftContent);
  leftLayout->addWidget(studyInfo_);
  leftLayout->addWidget(fragments_, 1);
  left->setWidget(leftContent);
  addDockWidget(Qt::LeftDockWidgetArea, left);

  auto* right = new QDockWidget(tr("View and tuning"), this);
  right->setObjectName("tuningDock");
  auto* tabs = new QTabWidget(right);
  layerPanel_ = new LayerPanel(*meshView_, tabs);
  tabs->addTab(layerPanel_, tr("View"));
  tabs->addTab(new TuningPanel(*controller_, tabs), tr("Tuning"));
  right->setWidget(tabs);
  addDockWidget(Qt::RightDockWidgetArea, right);

  status_ = new QLabel(tr("Ready"), this);
  progress_ = new QProgressBar(this);
  progress_->setMaximumWidth(220);
  progress_->hide();
  cancel_ = new QPushButton(tr("Cancel"), this);
  cancel_->hide();
  statusBar()->addWidget(status_, 1);
  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(cancel_);
  connect(cancel_, &QPushButton::clicked, controller_, &Controller::cancel);

  connect(&document_, &Document::busyChanged, this, [this](bool busy) {
    progress_->setVisible(busy);
    cancel_->setVisible(busy);
    if (busy) {
      progress_->setRange(0, 0);
      status_->setText(tr("Working on %1…").arg(document_.input()));
    } else {
      status_->setText(document_.hasResults() ? tr("Ready: %1").arg(document_.input())
                                              : tr("Ready"));
    }
  });
  connect(&document_, &Document::progress, this, [this](const QString& stage, int done, int total) {
    if (!document_.busy()) return;
    status_->setText(tr("%1: %2…").arg(document_.input(), stage));
    if (total > 0) {
      progress_->setRange(0, total);
      progress_->setValue(done);
    } else {
      progress_->setRange(0, 0);
    }
  });
  connect(&document_, &Document::failed, this, &MainWindow::showError);
  connect(&document_, &Document::resultsChanged, this, &MainWindow::updateStudyInfo);
  // A study counts as opened once it was read, whether or not its pipeline run succeeds.
  connect(&document_, &Document::studyChanged, this, [this] { addRecentFile(document_.input()); });
  setAcceptDrops(true);
  autosave_ = new Autosave(
      [this]() -> std::optional<Workspace> {
        if (document_.input().isEmpty()) return std::nullopt;
        return currentWorkspace();
      },
      this);
  buildMenus();
  resize(1280, 800);
  resizeDocks({left, right}, {300, 280}, Qt::Horizontal);
}

MainWindow::~MainWindow() = default;

QWidget* MainWindow::buildSlicePane() {
  auto* pane = new QWidget;
  auto* layout = new QVBoxLayout(pane);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* controls = new QHBoxLayout;
  auto* axis = new QComboBox(pane);
  axis->addItems({tr("Axial"), tr("Coronal"), tr("Sagittal")});
  auto* preset = new QComboBox(pane);
  preset->addItems({tr("Bone"), tr("Soft tissue")});
  auto* inner = new QCheckBox(tr("Removed inner contours"), pane);
  controls->addWidget(axis);
  controls->addWidget(preset);
  auto* slider = new QSlider(Qt::Horizontal, pane);
  layout->addLayout(controls);
  layout->addWidget(inner);
  layout->addWidget(sliceView_, 1);
  layout->addWidget(slider);
  histogram_ = new HuHistogram(*controller_, pane);
  layout->addWidget(histogram_);
  connect(axis, &QComboBox::currentIndexChanged, this,
          [this](int i) { sliceView_->setAxis(SliceAxis(i)); });
  connect(preset, &QComboBox::currentIndexChanged, this, [this](int i) {
    sliceView_->setWindowLevel(i == 0 ? bonePreset() : softTissuePreset());
  });
  connect(inner, &QCheckBox::toggled, sliceView_, &SliceView::setShowInner);
  connect(slider, &QSlider::valueChanged, sliceView_, &SliceView::setSlice);
  connect(sliceView_, &SliceView::sliceCountChanged, slider,
          [slider](int n) { slider->setRange(0, std::max(0, n - 1)); });
  connect(sliceView_, &SliceView::sliceChanged, slider, &QSlider::setValue);
  return pane;
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("Open DICOM &folder…"), QKeySequence::Open, this,
                  &MainWindow::openDicomFolder);
  file->addAction(tr("Open &volume file…"), this, &MainWindow::openVolumeFile);
  file->addAction(tr("Open &label map…"), this, &MainWindow::openLabelMap);
  recent_ = file->addMenu(tr("Open &recent"));
  recent_->setObjectName("recentMenu");
  connect(recent_, &QMenu::aboutToShow, this, &MainWindow::fillRecentMenu);
  fillRecentMenu();
  file->addSeparator();
  file->addAction(tr("&Export meshes…"), this, &MainWindow::exportMeshes);
  file->addAction(tr("Save &screenshot…"), this, &MainWindow::saveScreenshot);
  file->addSeparator();
  file->addAction(tr("Open &workspace…"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open workspace"), {},
                                                      tr("FragMesh workspace (*.json)"));
    if (!path.isEmpty()) loadWorkspaceFrom(path.toStdString());
  });
  file->addAction(tr("Save w&orkspace…"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save workspace"), "workspace.json",
                                                      tr("FragMesh workspace (*.json)"));
    if (!path.isEmpty()) saveWorkspaceTo(path.toStdString());
  });
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addAction(tr("&Reset camera"), this, [this] { meshView_->resetCamera(); });

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  QMenu* examples = help->addMenu(tr("&Examples"));
  for (const char* kind : {"patella", "longbone", "touching", "condyle", "mixed"}) {
    QString name = QString::fromUtf8(kind);
    name[0] = name[0].toUpper();
    examples->addAction(tr("%1 phantom").arg(name), this,
                        [this, kind] { controller_->open(QString("phantom:") + kind); });
  }
  help->addAction(tr("&About FragMesh"), this, &MainWindow::showAbout);
}

AboutDialog* MainWindow::showAbout() {
  QString text = versionText_;
  if (text.isEmpty())
    text =
        QString("%1 %2\n  Qt %3")
            .arg(QApplication::applicationName(), QApplication::applicationVersion(), qVersion());
  auto* dialog = new AboutDialog(text, this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->show();
  return dialog;
}

void MainWindow::openDicomFolder() {
  const QString folder = QFileDialog::getExistingDirectory(this, tr("Open DICOM folder"));
  if (!folder.isEmpty()) openPath(folder);
}

void MainWindow::fillRecentMenu() {
  recent_->clear();
  const QStringList files = recentFiles();
  for (int i = 0; i < files.size(); ++i) {
    const QFileInfo info(files[i]);
    QAction* action = recent_->addAction(
        QString("&%1 %2").arg((i + 1) % 10).arg(info.fileName().replace('&', "&&")), this,
        [this, path = files[i]] { openPath(path); });
    action->setToolTip(files[i]);
    action->setStatusTip(files[i]);
  }
  recent_->setToolTipsVisible(true);
  if (files.isEmpty()) recent_->addAction(tr("No recent studies"))->setEnabled(false);
  recent_->addSeparator();
  QAction* clear = recent_->addAction(tr("&Clear list"), this, [] { clearRecentFiles(); });
  clear->setEnabled(!files.isEmpty());
}

namespace {

/// The first local file or folder of a drag, or an empty string.
QString droppedPath(const QMimeData* mime) {
  if (!mime || !mime->hasUrls()) return {};
  for (const QUrl& url : mime->urls())
    if (url.isLocalFile() && QFileInfo::exists(url.toLocalFile())) return url.toLocalFile();
  return {};
}

}  // namespace

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (!droppedPath(event->mimeData()).isEmpty()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const QString path = droppedPath(event->mimeData());
  if (path.isEmpty()) return;
  event->acceptProposedAction();
  // Open after the drop returns: the source application waits for the drop to finish, and a
  // series chooser would block it.
  QTimer::singleShot(0, this, [this, path] { openPath(path); });
}

bool MainWindow::openPath(const QString& path, const QString& labels) {
  QString series;
  if (QFileInfo(path).isDir()) {
    std::vector<DicomSeries> all;
    QApplication::setOverrideCursor(Qt::WaitCursor);
    try {
      all = listDicomSeries(path.toStdString());
    } catch (const std::exception&) {
      // Not a usable DICOM folder: the load says why, in the same words as the CLI.
    }
    QApplication::restoreOverrideCursor();
    if (all.size() > 1) {
      SeriesChooser chooser(path, std::move(all), this);
      if (chooser.exec() != QDialog::Accepted || chooser.chosenUid().isEmpty()) return false;
      series = chooser.chosenUid();
    }
  }
  controller_->open(path, labels, series);
  return true;
}

void MainWindow::openVolumeFile() {
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open CT volume"), {}, tr("CT volumes (*.nii *.nii.gz *.nrrd *.nhdr *.mha *.mhd)"));
  if (!path.isEmpty()) openPath(path);
}

void MainWindow::openLabelMap() {
  if (document_.input().isEmpty()) {
    showError(tr("No study open"),
              tr("Open the CT study first; the label map must lie on its grid."));
    return;
  }
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open label map"), {}, tr("Label maps (*.nii *.nii.gz *.nrrd *.nhdr *.mha *.mhd)"));
  if (!path.isEmpty()) controller_->open(document_.input(), path, document_.seriesUid());
}

void MainWindow::exportMeshes() {
  if (document_.busy() || !document_.hasResults()) {
    showError(tr("Nothing to export"),
              tr("Wait for the pipeline to finish (or open a study first)."));
    return;
  }
  QDialog dialog(this);
  dialog.setWindowTitle(tr("Export meshes"));
  auto* form = new QFormLayout(&dialog);
  auto* format = new QComboBox(&dialog);
  format->addItems({"STL", "PLY", "OBJ", "VTP"});
  auto* frame = new QComboBox(&dialog);
  frame->addItems({tr("LPS (DICOM, ITK)"), tr("RAS (3D Slicer)")});
  auto* selected = new QRadioButton(tr("Selected fragment"), &dialog);
  auto* all = new QRadioButton(tr("All fragments"), &dialog);
  all->setChecked(true);
  form->addRow(tr("Format"), format);
  form->addRow(tr("Frame"), frame);
  form->addRow(selected);
  form->addRow(all);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  form->addRow(buttons);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  if (dialog.exec() != QDialog::Accepted) return;
  const QString folder = QFileDialog::getExistingDirectory(this, tr("Export into folder"));
  if (folder.isEmpty()) return;
  std::vector<std::size_t> which;
  std::size_t empty = 0;  // pieces whose sewing left no triangle: no file to write
  if (selected->isChecked() && document_.currentPiece() >= 0) {
    const FragmentMesher& m = *document_.pipeline().pieces()[std::size_t(document_.currentPiece())];
    if (const std::string why =
            m.emptyMeshReason(document_.pipeline().options().contours.simplifyToleranceMm);
        !why.empty()) {
      showError(tr("Nothing to export"),
                tr("This fragment has no mesh: %1.").arg(QString::fromStdString(why)));
      return;
    }
    which.push_back(std::size_t(document_.currentPiece()));
  } else {
    for (std::size_t i = 0; i < document_.pipeline().pieces().size(); ++i)
      if (document_.pipeline().pieces()[i]->sewing().soup.size() > 0)
        which.push_back(i);
      else
        ++empty;
  }
  try {
    const auto files = exportPieces(document_.pipeline(), which, folder.toStdString(),
                                    MeshFormat(format->currentIndex()),
                                    frame->currentIndex() == 0 ? Frame::Lps : Frame::Ras);
    status_->setText(
        tr("Exported %1 meshes into %2").arg(files.size()).arg(folder) +
        (empty ? tr(" (%1 pieces with no triangle left out: see their rows)").arg(empty) : ""));
  } catch (const std::exception& e) {
    showError(tr("Export failed"), QString::fromUtf8(e.what()) + tr("\n\nChoose another folder."));
  }
}

void MainWindow::saveScreenshot() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save screenshot"), "fragmesh.png",
                                                    tr("PNG images (*.png)"));
  if (path.isEmpty()) return;
  if (!meshView_->vtkWidget()->grabFramebuffer().save(path))
    showError(tr("Cannot save the screenshot"),
              tr("%1 could not be written: choose another folder.").arg(path));
}

void MainWindow::updateStudyInfo() {
  const Pipeline& p = document_.pipeline();
  if (!p.study().ct) return;
  const HuImage& ct = *p.study().ct;
  const auto size = ct.GetLargestPossibleRegion().GetSize();
  const auto spacing = ct.GetSpacing();
  const auto [lo, hi] = voxelRange(ct);
  QString text = tr("<b>%1</b><br>grid %2 × %3 × %4<br>spacing %5 × %6 × %7 mm<br>HU %8 … %9")
                     .arg(document_.input().toHtmlEscaped())
                     .arg(size[0])
                     .arg(size[1])
                     .arg(size[2])
                     .arg(spacing[0], 0, 'f', 3)
                     .arg(spacing[1], 0, 'f', 3)
                     .arg(spacing[2], 0, 'f', 3)
                     .arg(double(lo), 0, 'f', 0)
                     .arg(double(hi), 0, 'f', 0);
  if (p.study().allSeries.size() > 1)
    text += tr("<br>series %1 of %2: %3 (%4)")
                .arg(QString::fromStdString(p.study().seriesUid).toHtmlEscaped())
                .arg(p.study().allSeries.size())
                .arg(QString::fromStdString(p.study().seriesDescription).toHtmlEscaped())
                .arg(p.study().ct->GetLargestPossibleRegion().GetSize()[2]);
  if (!p.study().note.empty())
    text += "<br><i>" + QString::fromStdString(p.study().note).toHtmlEscaped() + "</i>";
  text += tr("<br>%1 pieces meshed").arg(p.pieces().size());
  for (const PieceProblem& problem : p.problems())
    text += tr("<br>label %1 piece %2 skipped: %3")
                .arg(problem.label)
                .arg(problem.piece)
                .arg(QString::fromStdString(problem.message).toHtmlEscaped());
  studyInfo_->setText(text);
}

void MainWindow::showError(const QString& title, const QString& message) {
  status_->setText(title);
  // Tests and scripted runs have no one to click OK.
  if (qEnvironmentVariableIsSet("FRAGMESH_NO_DIALOGS")) return;
  QMessageBox::warning(this, title, message);
}

Workspace MainWindow::currentWorkspace() const {
  Workspace w;
  w.input = document_.input().toStdString();
  w.labels = document_.labelsPath().toStdString();
  w.series = document_.seriesUid().toStdString();
  w.options = controller_->options();
  vtkCamera* camera = meshView_->vtkWidget()->renderer()->GetActiveCamera();
  CameraState c;
  camera->GetPosition(c.position.data());
  camera->GetFocalPoint(c.focalPoint.data());
  camera->GetViewUp(c.viewUp.data());
  c.viewAngle = camera->GetViewAngle();
  w.camera = c;
  for (std::size_t i = 0; i < kLayerCount; ++i)
    w.layers[toString(Layer(i))] = meshView_->layerVisible(Layer(i));
  w.coneLevel = meshView_->coneLevel();
  return w;
}

void MainWindow::saveWorkspaceTo(const std::filesystem::path& path) {
  try {
    saveWorkspace(currentWorkspace(), path);
  } catch (const std::exception& e) {
    showError(tr("Cannot save the workspace"), QString::fromUtf8(e.what()));
  }
}

void MainWindow::offerRecovery() {
  const QStringList orphans = Autosave::orphans();
  if (orphans.isEmpty()) return;
  const QString newest = orphans.front();
  const QString answer = qEnvironmentVariable("FRAGMESH_RECOVERY");
  bool restore = answer == "restore";
  if (answer.isEmpty()) {
    if (qEnvironmentVariableIsSet("FRAGMESH_NO_DIALOGS")) return;
    QString input;
    try {
      input = QString::fromStdString(loadWorkspace(newest.toStdString()).input);
    } catch (const std::exception&) {
      input = tr("(the file is damaged)");
    }
    restore = QMessageBox::question(
                  this, tr("Restore the last session?"),
                  tr("FragMesh did not close properly last time. Restore the session it "
                     "autosaved at %1?\n\nStudy: %2")
                      .arg(QFileInfo(newest).lastModified().toString(Qt::TextDate), input),
                  QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes) == QMessageBox::Yes;
  }
  if (restore) loadWorkspaceFrom(newest.toStdString());  // reads it at once; a bad one is reported
  for (const QString& f : orphans) QFile::remove(f);
}

void MainWindow::loadWorkspaceFrom(const std::filesystem::path& path) {
  Workspace w;
  try {
    w = loadWorkspace(path);
  } catch (const std::exception& e) {
    showError(tr("Cannot open the workspace"), QString::fromUtf8(e.what()));
    return;
  }
  for (std::size_t i = 0; i < kLayerCount; ++i) {
    const auto it = w.layers.find(toString(Layer(i)));
    if (it != w.layers.end()) meshView_->setLayerVisible(Layer(i), it->second);
  }
  controller_->setOptions(w.options);
  controller_->open(QString::fromStdString(w.input), QString::fromStdString(w.labels),
                    QString::fromStdString(w.series));
  // The camera and cone level apply once the results are drawn.
  auto connection = std::make_shared<QMetaObject::Connection>();
  *connection = connect(&document_, &Document::resultsChanged, this, [this, w, connection] {
    disconnect(*connection);
    meshView_->setConeLevel(w.coneLevel);
    if (w.camera) {
      vtkCamera* camera = meshView_->vtkWidget()->renderer()->GetActiveCamera();
      camera->SetPosition(w.camera->position.data());
      camera->SetFocalPoint(w.camera->focalPoint.data());
      camera->SetViewUp(w.camera->viewUp.data());
      camera->SetViewAngle(w.camera->viewAngle);
    }
    layerPanel_->refresh();
    meshView_->render();
  });
}

void MainWindow::saveModeScreenshots(const std::filesystem::path& folder) {
  std::filesystem::create_directories(folder);
  auto only = [this](std::initializer_list<Layer> layers) {
    for (std::size_t i = 0; i < kLayerCount; ++i) meshView_->setLayerVisible(Layer(i), false);
    for (Layer l : layers) meshView_->setLayerVisible(l, true);
    layerPanel_->refresh();
  };
  auto save = [&](const QImage& image, const char* name) {
    image.save(QString::fromStdString((folder / name).string()));
  };
  auto shoot3d = [&](const char* name) {
    QApplication::processEvents();
    save(meshView_->vtkWidget()->grabFramebuffer(), name);
  };
  meshView_->resetCamera();
  only({Layer::Mesh});
  QApplication::processEvents();
  save(grab().toImage(), "window.png");
  shoot3d("mesh.png");
  only({Layer::Points});
  shoot3d("points.png");
  only({Layer::Cones, Layer::Points});
  meshView_->setConeLevel(1);
  shoot3d("cones-level1.png");
  if (meshView_->maxConeLevel() >= 2) {
    meshView_->setConeLevel(2);
    shoot3d("cones-level2.png");
  }
  only({Layer::Patches});
  shoot3d("patches.png");
  only({Layer::Sewing});
  meshView_->setSewingStep(meshView_->sewingStepCount() / 2);
  layerPanel_->refresh();
  shoot3d("sewing-replay.png");
  only({Layer::Mesh, Layer::MarchingCubes});
  // Marching cubes runs in a worker: wait for its surfaces before framing and shooting them.
  QElapsedTimer mcTimer;
  mcTimer.start();
  while (meshView_->mcPending() && mcTimer.elapsed() < 600000)
    QApplication::processEvents(QEventLoop::AllEvents, 50);
  meshView_->resetCamera();
  layerPanel_->refresh();
  shoot3d("marching-cubes.png");
  only({Layer::Mesh});
  meshView_->resetCamera();
  const auto& pieces = document_.pipeline().pieces();
  if (!pieces.empty()) {
    // What a click in the middle of the view picks; where that misses (a gap between the
    // fragments), the first fragment's leaf facing the camera (anterior, -y).
    const VtkWidget& vtk = *meshView_->vtkWidget();
    const double scale = vtk.devicePixelRatioF();
    if (!meshView_->pickAt(int(vtk.width() * scale / 2), int(vtk.height() * scale / 2)))
      meshView_->selectCone(0, pieces[0]->tree().leafForDirection(Vec3(0, -1, 0)));
    meshView_->setIsolate(true);
    layerPanel_->refresh();
    shoot3d("isolate.png");
    meshView_->setIsolate(false);
  }
  sliceView_->setShowInner(true);
  QApplication::processEvents();
  save(sliceView_->grab().toImage(), "slices.png");
  sliceView_->setShowInner(false);
  sliceView_->setAxis(SliceAxis::Coronal);
  sliceView_->setWindowLevel(softTissuePreset());
  QApplication::processEvents();
  save(sliceView_->grab().toImage(), "slices-coronal.png");
  sliceView_->setAxis(SliceAxis::Axial);
  sliceView_->setWindowLevel(bonePreset());
}

}  // namespace fm::ui
