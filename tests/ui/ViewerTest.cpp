// The viewer on the patella phantom: the fragment list, the sewing replay, stage-wise re-runs,
// picking and isolation, workspace and export, and image regressions of four view modes.
#include "DicomFolder.h"
#include "ImageCompare.h"

#include "app/cli/Version.h"

#include "core/imaging/ImageWrite.h"
#include "core/pipeline/Parameters.h"
#include "core/pipeline/StudySource.h"
#include "ui/AboutDialog.h"
#include "ui/Autosave.h"
#include "ui/ContourCrossings.h"
#include "ui/FragmentTable.h"
#include "ui/HuHistogram.h"
#include "ui/Isolation.h"
#include "ui/LayerPanel.h"
#include "ui/MainWindow.h"
#include "ui/MeshExport.h"
#include "ui/MeshView.h"
#include "ui/RecentFiles.h"
#include "ui/SeriesChooser.h"
#include "ui/SliceView.h"
#include "ui/SurfaceFormat.h"
#include "ui/VtkWidget.h"
#include "ui/Workspace.h"

#include <QApplication>
#include <QDateTime>
#include <QDir>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QLabel>
#include <QMenu>
#include <QMimeData>
#include <QPointer>
#include <QProcess>
#include <QSignalSpy>
#include <QSlider>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>

using namespace fm;
using namespace fm::ui;
using fm::ui::test::checkAgainstBaseline;
using fm::ui::test::writeDicomSeries;

class ViewerTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<MainWindow> window_;

  /// Calls @p answer on the modal dialog of type @p D as soon as it shows (a nested event loop).
  template <class D>
  void whenModal(std::function<void(D&)> answer) {
    auto* poll = new QTimer(this);
    connect(poll, &QTimer::timeout, this, [poll, answer] {
      if (auto* dialog = qobject_cast<D*>(QApplication::activeModalWidget())) {
        poll->deleteLater();
        poll->stop();
        answer(*dialog);
      }
    });
    poll->start(20);
  }

  /// Opens the patella phantom again (after a test that opened something else).
  void reopenPatella() {
    window_->controller().open("phantom:patella");
    QVERIFY(window_->controller().waitForIdle());
    QVERIFY(window_->document().hasResults());
  }

  const FragmentMesher& piece0() { return *window_->document().pipeline().pieces().at(0); }

  /// Shows exactly @p layers, from the standard camera, and returns the 3D view's pixels.
  QImage render3d(std::initializer_list<Layer> layers) {
    MeshView& view = window_->meshView();
    for (std::size_t i = 0; i < kLayerCount; ++i) view.setLayerVisible(Layer(i), false);
    for (Layer l : layers) view.setLayerVisible(l, true);
    view.resetCamera();
    QApplication::processEvents();
    return view.vtkWidget()->grabFramebuffer();
  }

 private slots:
  void initTestCase() {
    window_ = std::make_unique<MainWindow>();
    window_->resize(1280, 800);
    // Fixed pixel sizes keep the image baselines independent of the docks' layout.
    window_->meshView().vtkWidget()->setFixedSize(480, 360);
    window_->sliceView().setFixedSize(360, 360);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    window_->controller().open("phantom:patella");
    QVERIFY(window_->controller().waitForIdle());
    QVERIFY(window_->document().hasResults());
    QApplication::processEvents();
  }

  void cleanupTestCase() { window_.reset(); }

  void openPatella() {
    const Pipeline& p = window_->document().pipeline();
    QVERIFY(!p.pieces().empty());
    FragmentTable& table = window_->fragmentTable();
    QCOMPARE(table.rowCount(), int(p.pieces().size()));
    for (int row = 0; row < table.rowCount(); ++row) {
      const FragmentMesher& m = *p.pieces()[std::size_t(row)];
      QCOMPARE(table.item(row, FragmentTable::Label)->text(), QString::number(m.contours().label));
      QCOMPARE(table.item(row, FragmentTable::Triangles)->text(),
               QString::number(m.sewing().soup.size()));
      QCOMPARE(table.item(row, FragmentTable::Closed)->text(), m.report().closed ? "yes" : "no");
      QCOMPARE(table.item(row, FragmentTable::Manifold)->text(),
               m.report().manifold ? "yes" : "no");
    }
    // The patella phantom meshes into one closed, manifold fragment.
    QVERIFY(piece0().report().closed);
    QVERIFY(piece0().report().manifold);
  }

  void sewingReplayEnd() {
    QSlider* slider = window_->layerPanel().stepSlider();
    const SewingResult& s = piece0().sewing();
    QCOMPARE(slider->maximum(), int(s.steps.size()) - 1);
    slider->setValue(0);
    QCOMPARE(window_->meshView().shownCount(Layer::Sewing), s.steps[0].end);
    slider->setValue(slider->maximum());
    QVERIFY(window_->meshView().layerVisible(Layer::Sewing));
    QCOMPARE(window_->meshView().shownCount(Layer::Sewing), s.soup.size());
  }

  void sewingThresholdReRunsOnlySewing() {
    const Pipeline& p = window_->document().pipeline();
    const auto before = piece0().runs();
    const std::size_t segmentations = p.runs(Stage::Segmentation),
                      contours = p.runs(Stage::Contours);
    const double gap = findParameter("sewing.max_gap_mm")->get(window_->controller().options());
    window_->controller().setParameter("sewing.max_gap_mm", gap + 0.5);
    QVERIFY(window_->controller().waitForIdle());
    const auto after = piece0().runs();
    QCOMPARE(p.runs(Stage::Segmentation), segmentations);
    QCOMPARE(p.runs(Stage::Contours), contours);
    for (Stage s : {Stage::Tree, Stage::Clusters, Stage::Patches})
      QCOMPARE(after[index(s)], before[index(s)]);
    QCOMPARE(after[index(Stage::Sewing)], before[index(Stage::Sewing)] + 1);
    QCOMPARE(after[index(Stage::Validation)], before[index(Stage::Validation)] + 1);
  }

  void pickIsolatesCone() {
    MeshView& view = window_->meshView();
    render3d({Layer::Mesh});
    // A click in the middle of the view hits the fragment and selects the leaf there.
    QVERIFY(view.pickAt(240, 180));
    QVERIFY(view.selection().has_value());
    QCOMPARE(view.selection()->piece, 0);
    const TetraTree& tree = piece0().tree();
    const TriangleSoup& soup = piece0().sewing().soup;
    const NodeId leaf = view.selection()->leaf;
    QVERIFY(tree.node(leaf).isLeaf());

    view.setIsolate(true);
    // The cone's own triangles, and the seams made above it (up to the root: neighbour seams,
    // caps) with a vertex among the cone's points.
    auto expectedFor = [&](NodeId node) {
      auto within = [&](NodeId n, NodeId ancestor) {
        for (; n != kNoNode; n = tree.node(n).parent)
          if (n == ancestor) return true;
        return false;
      };
      std::vector<std::size_t> own, seams;
      for (std::size_t t = 0; t < soup.size(); ++t) {
        if (soup.cone[t] < 0) continue;
        const NodeId made = NodeId(soup.cone[t]);
        bool touches = false;
        for (PointId p : soup.triangles[t]) touches |= within(tree.leafOf(p), node);
        if (within(made, node))
          own.push_back(t);
        else if (within(node, made) && touches)
          seams.push_back(t);
      }
      return std::make_pair(own, seams);
    };
    const auto [own, seams] = expectedFor(leaf);
    std::vector<std::size_t> expected;
    for (std::size_t t = 0; t < soup.size(); ++t)
      if (soup.cone[t] == int(leaf)) expected.push_back(t);
    QCOMPARE(own, expected);  // a leaf has nothing below it
    QVERIFY(!expected.empty());
    QVERIFY(!seams.empty());
    std::vector<std::size_t> shown = own;
    shown.insert(shown.end(), seams.begin(), seams.end());
    std::sort(shown.begin(), shown.end());
    QCOMPARE(view.isolated(), shown);
    QCOMPARE(view.shownCount(Layer::Mesh), shown.size());

    // One level up: every triangle made in the parent cone or below, and the seams above it.
    view.setLod(1);
    const NodeId parent = tree.node(leaf).level > 1 ? tree.node(leaf).parent : leaf;
    QCOMPARE(view.selectedNode(), parent);
    const auto [ownWider, seamsWider] = expectedFor(parent);
    std::vector<std::size_t> wider = ownWider;
    wider.insert(wider.end(), seamsWider.begin(), seamsWider.end());
    std::sort(wider.begin(), wider.end());
    QCOMPARE(view.isolated(), wider);
    QVERIFY(ownWider.size() >= own.size());
    view.setLod(0);
    view.setIsolate(false);
    QCOMPARE(view.shownCount(Layer::Mesh), soup.size());
  }

  void badInputKeepsResults() {
    render3d({Layer::Mesh});
    const std::size_t shown = window_->meshView().shownCount(Layer::Mesh);
    QSignalSpy failed(&window_->document(), &Document::failed);
    window_->controller().open("/nonexistent/ct.nii.gz");
    QVERIFY(window_->controller().waitForIdle());
    QCOMPARE(failed.count(), 1);
    QVERIFY2(failed.at(0).at(1).toString().contains("nonexistent"),
             qPrintable(failed.at(0).at(1).toString()));
    // The study that was open stays open, and what was drawn stays drawn.
    QCOMPARE(window_->document().input(), QString("phantom:patella"));
    QCOMPARE(window_->meshView().shownCount(Layer::Mesh), shown);
  }

  void runKeepsGuiResponsive() {
    render3d({Layer::Mesh});
    const std::size_t shown = window_->meshView().shownCount(Layer::Mesh);
    int ticks = 0;
    QTimer timer;
    connect(&timer, &QTimer::timeout, [&] { ++ticks; });
    timer.start(1);
    window_->controller().setParameter("tree.max_leaf_points", 200);
    window_->controller().runNow();
    QVERIFY(window_->document().busy());
    // While the worker runs, the view still shows the previous mesh.
    QCOMPARE(window_->meshView().shownCount(Layer::Mesh), shown);
    window_->controller().cancel();
    QVERIFY(window_->controller().waitForIdle());
    QVERIFY(!window_->document().busy());
    QVERIFY(ticks > 0);
    QCOMPARE(window_->meshView().shownCount(Layer::Mesh), shown);
    // A run after a cancel brings every stage up to date.
    window_->controller().setParameter("tree.max_leaf_points", 200);
    window_->controller().runNow();
    QVERIFY(window_->controller().waitForIdle());
    QVERIFY(window_->document().hasResults());
    QVERIFY(window_->meshView().maxConeLevel() >= 2);
  }

  void workspaceRoundTrip() {
    QTemporaryDir dir;
    const std::filesystem::path path = (dir.path() + "/w.json").toStdString();
    window_->controller().setParameter("patches.finish_factor", 2.5);
    QVERIFY(window_->controller().waitForIdle());
    window_->saveWorkspaceTo(path);
    Workspace w;
    try {
      w = loadWorkspace(path);
    } catch (const std::exception& e) {
      QFAIL(e.what());
    }
    QCOMPARE(QString::fromStdString(w.input), QString("phantom:patella"));
    for (const Parameter& p : parameters())
      QCOMPARE(p.get(w.options), p.get(window_->controller().options()));
    QVERIFY(w.camera.has_value());
  }

  void exportAll() {
    QTemporaryDir dir;
    const Pipeline& p = window_->document().pipeline();
    const auto files = exportPieces(p, {0}, dir.path().toStdString(), MeshFormat::Stl, Frame::Lps);
    QCOMPARE(files.size(), std::size_t(1));
    // Binary STL: 80-byte header, a count, 50 bytes per triangle.
    QCOMPARE(std::filesystem::file_size(files[0]), 84 + 50 * piece0().sewing().soup.size());
  }

  void imageSlices() {
    SliceView& slices = window_->sliceView();
    slices.setAxis(SliceAxis::Axial);
    slices.setSlice(slices.sliceCount() / 2);
    slices.setWindowLevel(bonePreset());
    slices.setShowInner(true);
    QVERIFY(slices.shownContours() > 0);
    const QString why = checkAgainstBaseline(slices.grab().toImage(), "slices");
    QVERIFY2(why.isEmpty(), qPrintable(why));
  }

  void imageConesLevel1() {
    window_->meshView().setConeLevel(1);
    const QString why =
        checkAgainstBaseline(render3d({Layer::Cones, Layer::Points}), "cones-level1");
    QVERIFY2(why.isEmpty(), qPrintable(why));
  }

  void imagePatches() {
    const QString why = checkAgainstBaseline(render3d({Layer::Patches}), "patches");
    QVERIFY2(why.isEmpty(), qPrintable(why));
  }

  void imageMesh() {
    const QString why = checkAgainstBaseline(render3d({Layer::Mesh}), "mesh");
    QVERIFY2(why.isEmpty(), qPrintable(why));
  }

  void aboutShowsVersions() {
    window_->setVersionText(QString::fromStdString(versionText("fragmesh")));
    QPointer<AboutDialog> about = window_->showAbout();
    QVERIFY(QTest::qWaitForWindowExposed(about.data()));
    const QString text = about->text();
    QVERIFY2(text.contains(QString("fragmesh %1 (git ").arg(FRAGMESH_VERSION)), qPrintable(text));
    for (const char* library : {"VTK 9", "ITK 5", "OpenMesh ", "GDCM ", "Qt 6"})
      QVERIFY2(text.contains(library), qPrintable(text));
    about->grab().save(FRAGMESH_TEST_BINARY_DIR "/about.png");  // to look at, not compared
    about->close();
    QTRY_VERIFY(about.isNull());  // deleted on close
  }

  void seriesChooserDefaultsToLargest() {
    const std::vector<DicomSeries> series = {
        {"1.2.3.1", "scout", "CT", std::vector<std::string>(2)},
        {"1.2.3.2", "bone 1 mm", "CT", std::vector<std::string>(40)},
        {"1.2.3.3", "dose report", "SR", std::vector<std::string>(1)}};
    SeriesChooser chooser("/study", series);
    QCOMPARE(chooser.table()->rowCount(), 3);
    QCOMPARE(chooser.table()->item(0, SeriesChooser::Description)->text(), QString("scout"));
    QCOMPARE(chooser.table()->item(1, SeriesChooser::Slices)->text(), QString("40"));
    QCOMPARE(chooser.table()->item(2, SeriesChooser::Modality)->text(), QString("SR"));
    QCOMPARE(chooser.largestRow(), 1);
    QCOMPARE(chooser.chosenUid(), QString("1.2.3.2"));
    chooser.selectRow(2);
    QCOMPARE(chooser.chosenUid(), QString("1.2.3.3"));
  }

  void dicomFolderChoosesSeries() {
    QTemporaryDir dir;
    const std::filesystem::path folder = dir.path().toStdString();
    const QString thin = "1.2.826.0.1.3680043.2.1125.10", thick = "1.2.826.0.1.3680043.2.1125.20";
    writeDicomSeries(folder, thin.toStdString(), "thin", 8, 40);
    writeDicomSeries(folder, thick.toStdString(), "thick", 5, 32);

    // The largest series is offered first; the user picks the other one.
    QString offered;
    int rows = 0;
    whenModal<SeriesChooser>([&](SeriesChooser& chooser) {
      rows = chooser.table()->rowCount();
      offered = chooser.chosenUid();
      chooser.grab().save(FRAGMESH_TEST_BINARY_DIR "/series-chooser.png");  // to look at
      for (int row = 0; row < rows; ++row)
        if (chooser.table()->item(row, SeriesChooser::Uid)->text().startsWith(thick))
          chooser.selectRow(row);
      chooser.accept();
    });
    QVERIFY(window_->openPath(dir.path()));
    QVERIFY(window_->controller().waitForIdle());
    // GDCM names a series by its UID followed by details of its geometry.
    QCOMPARE(rows, 2);
    QVERIFY2(offered.startsWith(thin), qPrintable(offered));
    const Study& study = window_->document().pipeline().study();
    QVERIFY(QString::fromStdString(study.seriesUid).startsWith(thick));
    QCOMPARE(study.allSeries.size(), std::size_t(2));
    QCOMPARE(int(study.ct->GetLargestPossibleRegion().GetSize()[2]), 5);
    QCOMPARE(window_->document().seriesUid().toStdString(), study.seriesUid);

    // The default answer loads the largest; cancelling keeps what is open.
    whenModal<SeriesChooser>([](SeriesChooser& chooser) { chooser.accept(); });
    QVERIFY(window_->openPath(dir.path()));
    QVERIFY(window_->controller().waitForIdle());
    QVERIFY(
        QString::fromStdString(window_->document().pipeline().study().seriesUid).startsWith(thin));
    QCOMPARE(
        int(window_->document().pipeline().study().ct->GetLargestPossibleRegion().GetSize()[2]), 8);
    whenModal<SeriesChooser>([](SeriesChooser& chooser) { chooser.reject(); });
    QVERIFY(!window_->openPath(dir.path()));
    QVERIFY(window_->document().seriesUid().startsWith(thin));
    reopenPatella();
  }

  void planeCrossingsOnHandMadeContours() {
    Contour triangle;
    triangle.slice = 3;
    triangle.grid = {Vec2(0, 0), Vec2(8, 0), Vec2(4, 8)};
    const std::vector<Contour> contours = {triangle};
    auto us = [&](CutPlane plane, double position) {
      std::vector<double> out;
      for (const PlaneCrossing& c : planeCrossings(contours, plane, position)) {
        out.push_back(c.u);
        if (c.slice != 3) out.push_back(-1);
      }
      return out;
    };
    QCOMPARE(us(CutPlane::Coronal, 4), std::vector<double>({6, 2}));
    // Through the apex: the vertex on the plane crosses once.
    QCOMPARE(us(CutPlane::Sagittal, 4), std::vector<double>({0, 8}));
    QCOMPARE(us(CutPlane::Sagittal, 2), std::vector<double>({0, 4}));
    // Along the bottom edge, and beside the contour: nothing crosses.
    QCOMPARE(us(CutPlane::Coronal, 0), std::vector<double>());
    QCOMPARE(us(CutPlane::Coronal, 9), std::vector<double>());
  }

  void coronalContoursOnMaskBoundary() {
    SliceView& slices = window_->sliceView();
    const PieceMask& piece = window_->document().pipeline().mask(0);
    const auto box = piece.mask->GetLargestPossibleRegion().GetSize();
    auto inside = [&](long i, long j, long k) {
      const std::array<long, 3> g = {i - piece.offset[0], j - piece.offset[1], k - piece.offset[2]};
      for (int d = 0; d < 3; ++d)
        if (g[std::size_t(d)] < 0 || g[std::size_t(d)] >= long(box[std::size_t(d)])) return false;
      return piece.mask->GetPixel({{g[0], g[1], g[2]}}) != 0;
    };
    for (SliceAxis axis : {SliceAxis::Coronal, SliceAxis::Sagittal}) {
      slices.setAxis(axis);
      std::size_t count = 0;
      for (int slice : {slices.sliceCount() / 3, slices.sliceCount() / 2}) {
        slices.setSlice(slice);
        QCOMPARE(slices.shownContours(), std::size_t(0));
        const auto shown = slices.shownCrossings();
        QCOMPARE(shown.size(), std::size_t(1));
        for (const PlaneCrossing& c : shown[0].second) {
          // Marching squares puts a point halfway between an inside and an outside voxel.
          const long below = long(std::floor(c.u));
          QCOMPARE(c.u - double(below), 0.5);
          const bool a = axis == SliceAxis::Coronal ? inside(below, slice, c.slice)
                                                    : inside(slice, below, c.slice);
          const bool b = axis == SliceAxis::Coronal ? inside(below + 1, slice, c.slice)
                                                    : inside(slice, below + 1, c.slice);
          QVERIFY2(a != b, qPrintable(QString("crossing %1 on slice %2").arg(c.u).arg(c.slice)));
          ++count;
        }
      }
      QVERIFY(count > 20);
    }
    slices.setAxis(SliceAxis::Axial);
  }

  void imageSlicesCoronal() {
    SliceView& slices = window_->sliceView();
    slices.setAxis(SliceAxis::Coronal);
    slices.setWindowLevel(bonePreset());
    QVERIFY(!slices.shownCrossings().at(0).second.empty());
    const QString why = checkAgainstBaseline(slices.grab().toImage(), "slices-coronal");
    QVERIFY2(why.isEmpty(), qPrintable(why));

    // Slices thinner on screen than the pen still show their crossings (as dots).
    auto colourPixels = [&] {
      const QImage image = slices.grab().toImage().convertToFormat(QImage::Format_RGB32);
      const QColor c = window_->document().style(0).color.lighter(130);
      int n = 0;
      for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
          const QColor p = image.pixelColor(x, y);
          n += std::abs(p.red() - c.red()) + std::abs(p.green() - c.green()) +
                   std::abs(p.blue() - c.blue()) <
               30;
        }
      return n;
    };
    QVERIFY(colourPixels() > 50);
    slices.setFixedSize(360, 100);
    QApplication::processEvents();
    QVERIFY(colourPixels() > 20);
    slices.setFixedSize(360, 360);
    slices.setAxis(SliceAxis::Axial);
  }

  void histogramDragSetsThreshold() {
    HuHistogram& histogram = window_->histogram();
    QVERIFY(histogram.isVisible());
    QTRY_VERIFY(!histogram.counts().empty());  // counted in a worker
    // Every voxel within the threshold's range (-1000 .. 4000 HU) is counted once; air below
    // -1000 HU is left out.
    std::size_t counted = 0, expected = 0;
    for (std::size_t c : histogram.counts()) counted += c;
    const HuImage& ct = *window_->document().pipeline().study().ct;
    const float* v = ct.GetBufferPointer();
    for (std::size_t i = 0; i < ct.GetLargestPossibleRegion().GetNumberOfPixels(); ++i)
      expected += v[i] >= -1000 && v[i] <= 4000;
    QCOMPARE(counted, expected);

    const Pipeline& p = window_->document().pipeline();
    const std::size_t segmentations = p.runs(Stage::Segmentation);
    const double before = window_->controller().options().segmentation.thresholdHu;
    const double target = before + 120;
    const int y = histogram.height() / 2;
    QTest::mousePress(&histogram, Qt::LeftButton, {}, QPoint(int(histogram.xOf(before)), y));
    // A drag in steps: each step shows at once, the pipeline re-runs once at the end.
    for (int step = 1; step <= 6; ++step) {
      const double hu = before + (target - before) * step / 6;
      QTest::mouseMove(&histogram, QPoint(int(std::round(histogram.xOf(hu))), y));
    }
    const int x = int(std::round(histogram.xOf(target)));
    QTest::mouseRelease(&histogram, Qt::LeftButton, {}, QPoint(x, y));
    const double dropped = std::round(histogram.huAt(x) / 10) * 10;
    QVERIFY(std::abs(dropped - target) <= 10 + histogram.binWidthHu());
    QCOMPARE(window_->controller().options().segmentation.thresholdHu, dropped);
    auto* spin = window_->findChild<QDoubleSpinBox*>("segmentation.threshold_hu");
    QVERIFY(spin);
    QCOMPARE(spin->value(), dropped);
    QVERIFY(window_->controller().waitForIdle());
    QCOMPARE(p.options().segmentation.thresholdHu, dropped);
    QCOMPARE(p.runs(Stage::Segmentation), segmentations + 1);
    QVERIFY(window_->document().hasResults());
    histogram.grab().save(FRAGMESH_TEST_BINARY_DIR "/histogram.png");  // to look at
  }

  void marchingCubesOffGuiThread() {
    MeshView& view = window_->meshView();
    QSignalSpy changed(&view, &MeshView::mcChanged);
    view.setLayerVisible(Layer::MarchingCubes, true);
    // Showing the layer only starts the worker: nothing is there yet, and the GUI goes on.
    QVERIFY(view.mcPending());
    QVERIFY(!view.mcNumbers().has_value());
    QCOMPARE(view.shownCount(Layer::MarchingCubes), std::size_t(0));
    QTRY_VERIFY_WITH_TIMEOUT(!view.mcPending(), 120000);
    QVERIFY(changed.count() >= 2);  // started, then done
    const auto n = view.mcNumbers();
    QVERIFY(n.has_value());
    const Pipeline& p = window_->document().pipeline();
    const McSurface direct = marchingCubes(p.mask(0), gridFrameOf(*p.labels()));
    QCOMPARE(n->mcTriangles, direct.triangles.size());
    QCOMPARE(n->mcVertices, direct.positions.size());
    QCOMPARE(view.shownCount(Layer::MarchingCubes), direct.triangles.size());
    // A re-run drops the surfaces; they are made again, off the GUI thread, for the new results.
    window_->controller().setParameter("sewing.max_gap_mm", 3.5);
    QVERIFY(window_->controller().waitForIdle());
    QTRY_VERIFY_WITH_TIMEOUT(!view.mcPending(), 120000);
    QCOMPARE(view.shownCount(Layer::MarchingCubes), direct.triangles.size());
    QVERIFY(view.mcNumbers().has_value());
    view.setLayerVisible(Layer::MarchingCubes, false);
  }

  void workspaceRefusesCorruptAndFuture() {
    QTemporaryDir dir;
    auto write = [&](const char* name, const std::string& text) {
      const std::filesystem::path path = dir.filePath(name).toStdString();
      std::ofstream(path) << text;
      return path;
    };
    auto refusal = [](const std::filesystem::path& path) -> QString {
      try {
        loadWorkspace(path);
      } catch (const InputError& e) {
        return QString::fromUtf8(e.what());
      } catch (const std::exception& e) {
        return QString("not an InputError: ") + e.what();
      }
      return {};
    };
    const std::filesystem::path good = dir.filePath("good.json").toStdString();
    window_->saveWorkspaceTo(good);
    std::ifstream in(good);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    QVERIFY(refusal(good).isEmpty());

    const auto truncated = write("truncated.json", text.substr(0, text.size() / 2));
    QString why = refusal(truncated);
    QVERIFY2(why.contains("damaged or not a FragMesh workspace"), qPrintable(why));
    why = refusal(write("array.json", "[1, 2, 3]"));
    QVERIFY2(why.contains("not a JSON object"), qPrintable(why));

    std::string future = text;
    const std::string version = "\"version\": " + std::to_string(kWorkspaceVersion);
    QVERIFY(future.find(version) != std::string::npos);
    future.replace(future.find(version), version.size(), "\"version\": 99");
    const auto fromTheFuture = write("future.json", future);
    why = refusal(fromTheFuture);
    QVERIFY2(why.contains("newer FragMesh") && why.contains("version 99") &&
                 why.contains("update FragMesh"),
             qPrintable(why));
    why =
        refusal(write("text-version.json", R"({"format": "fragmesh-workspace", "version": "1"})"));
    QVERIFY2(why.contains("\"version\" must be a whole number"), qPrintable(why));

    // The viewer says so and keeps the open study.
    for (const auto& bad : {truncated, fromTheFuture}) {
      window_->loadWorkspaceFrom(bad);
      QVERIFY(!window_->document().busy());
      QCOMPARE(window_->document().input(), QString("phantom:patella"));
      QStringList shown;
      for (const QLabel* label : window_->statusBar()->findChildren<QLabel*>())
        shown << label->text();
      QVERIFY2(shown.contains("Cannot open the workspace"), qPrintable(shown.join(", ")));
    }
  }

  void autosaveWritesWhenChanged() {
    Autosave& autosave = window_->autosave();
    QVERIFY(autosave.path().startsWith(Autosave::folder()));
    QVERIFY(
        autosave.path().endsWith(QString("autosave-%1.json").arg(QApplication::applicationPid())));
    autosave.saveNow();  // whatever the timer has not written yet
    QVERIFY(QFile::exists(autosave.path()));
    QVERIFY(!autosave.saveNow());  // nothing changed
    window_->controller().setParameter("sewing.max_gap_mm", 4.5);
    QVERIFY(autosave.saveNow());
    const Workspace saved = loadWorkspace(autosave.path().toStdString());
    QCOMPARE(saved.input, std::string("phantom:patella"));
    QCOMPARE(saved.options.sewing.maxGapMm, 4.5);
    // Written atomically: no temporary file stays beside it; this session's file is no orphan.
    QCOMPARE(QDir(Autosave::folder()).entryList(QDir::Files),
             QStringList({QFileInfo(autosave.path()).fileName()}));
    QVERIFY(Autosave::orphans().isEmpty());

    // The timer saves a change by itself.
    autosave.setIntervalSeconds(1);
    const QDateTime before = QFileInfo(autosave.path()).lastModified();
    window_->controller().setParameter("sewing.max_gap_mm", 3.5);
    QTRY_VERIFY_WITH_TIMEOUT(
        loadWorkspace(autosave.path().toStdString()).options.sewing.maxGapMm == 3.5, 5000);
    QVERIFY(QFileInfo(autosave.path()).lastModified() >= before);
    QVERIFY(window_->controller().waitForIdle());

    // A clean exit removes its autosave.
    QString path;
    {
      Autosave other([] { return std::optional<Workspace>(Workspace{}); });
      QVERIFY(other.saveNow());
      path = other.path();
      QVERIFY(QFile::exists(path));
    }
    QVERIFY(!QFile::exists(path));
  }

  void crashRecoveryRestoresSession() {
    // A viewer with a non-default option, killed once it autosaved: an unclean exit.
    QTemporaryDir dir;
    Workspace w;
    w.input = "phantom:patella";
    w.options.sewing.maxGapMm = 4.5;
    const std::filesystem::path workspace = dir.filePath("w.json").toStdString();
    saveWorkspace(w, workspace);
    QProcess viewer;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("FRAGMESH_AUTOSAVE_SECONDS", "1");
    viewer.setProcessEnvironment(env);
    viewer.start(FRAGMESH_GUI_BINARY, {"--workspace", QString::fromStdString(workspace.string())});
    QVERIFY(viewer.waitForStarted());
    const QString left = Autosave::folder() + QString("/autosave-%1.json").arg(viewer.processId());
    QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(left), 60000);
    viewer.kill();
    QVERIFY(viewer.waitForFinished());
    QCOMPARE(Autosave::orphans(), QStringList({left}));

    QCOMPARE(window_->controller().options().sewing.maxGapMm, SewingOptions{}.maxGapMm);
    qputenv("FRAGMESH_RECOVERY", "restore");
    window_->offerRecovery();
    qunsetenv("FRAGMESH_RECOVERY");
    QCOMPARE(window_->controller().options().sewing.maxGapMm, 4.5);
    QVERIFY(window_->controller().waitForIdle());
    QCOMPARE(window_->document().input(), QString("phantom:patella"));
    QCOMPARE(window_->document().pipeline().options().sewing.maxGapMm, 4.5);
    QVERIFY(window_->document().hasResults());
    QVERIFY(!QFile::exists(left));
    QVERIFY(Autosave::orphans().isEmpty());
  }

  void recentFilesOrderAndDedupe() {
    QStringList list;
    for (const char* p : {"/a", "/b", "/c"}) list = pushRecentFile(list, p);
    QCOMPARE(list, QStringList({"/c", "/b", "/a"}));
    list = pushRecentFile(list, "/a");
    QCOMPARE(list, QStringList({"/a", "/c", "/b"}));
    // One folder, however it is spelled.
    list = pushRecentFile(list, "/b/");
    list = pushRecentFile(list, "/x/../c");
    QCOMPARE(list, QStringList({"/c", "/b", "/a"}));
    for (int i = 0; i < 12; ++i) list = pushRecentFile(list, QString("/f%1").arg(i));
    QCOMPARE(list.size(), kMaxRecentFiles);
    QCOMPARE(list.front(), QString("/f11"));
    QCOMPARE(list.back(), QString("/f2"));

    // The stored list: most recent first, phantoms not recorded, missing studies dropped.
    clearRecentFiles();
    QTemporaryDir dir;
    const QString one = dir.filePath("one.nii.gz"), two = dir.filePath("two.nrrd");
    for (const QString& f : {one, two}) {
      QFile file(f);
      QVERIFY(file.open(QIODevice::WriteOnly));
    }
    addRecentFile(one);
    addRecentFile("phantom:patella");
    addRecentFile(two);
    addRecentFile(one);
    QCOMPARE(recentFiles(), QStringList({one, two}));
    QVERIFY(QFile::remove(one));
    QCOMPARE(recentFiles(), QStringList({two}));
    addRecentFile(dir.path());
    QCOMPARE(recentFiles(), QStringList({dir.path(), two}));
    clearRecentFiles();
    QVERIFY(recentFiles().isEmpty());
  }

  void dropOpensStudy() {
    QTemporaryDir dir;
    const QString volume = dir.filePath("patella.nii.gz");
    writeImage(*openStudy("phantom:patella", {}).study.ct, volume.toStdString());
    clearRecentFiles();

    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(volume)});
    const QPoint at = window_->rect().center();
    QDragEnterEvent enter(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(window_.get(), &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent drop(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(window_.get(), &drop);
    QVERIFY(drop.isAccepted());
    QTRY_COMPARE(window_->document().input(), volume);
    QVERIFY(window_->controller().waitForIdle());
    QVERIFY(window_->document().hasResults());
    QCOMPARE(window_->document().pipeline().pieces().size(), std::size_t(1));
    QCOMPARE(recentFiles(), QStringList({volume}));

    // File ▸ Open recent lists it, and choosing it opens it again.
    auto* recent = window_->findChild<QMenu*>("recentMenu");
    QVERIFY(recent);
    emit recent->aboutToShow();
    QCOMPARE(recent->actions().front()->toolTip(), volume);
    reopenPatella();
    recent->actions().front()->trigger();
    QVERIFY(window_->controller().waitForIdle());
    QCOMPARE(window_->document().input(), volume);

    // Something that is not a local file is refused at the door.
    QMimeData text;
    text.setText("phantom:patella");
    QDragEnterEvent refused(at, Qt::CopyAction, &text, Qt::LeftButton, Qt::NoModifier);
    refused.setAccepted(false);
    QApplication::sendEvent(window_.get(), &refused);
    QVERIFY(!refused.isAccepted());
    reopenPatella();
  }
};

int main(int argc, char** argv) {
  // Settings (recent files) and autosaves go to a folder of the test's own, never the user's.
  QTemporaryDir home;
  qputenv("XDG_CONFIG_HOME", QFile::encodeName(home.filePath("config")));
  qputenv("XDG_DATA_HOME", QFile::encodeName(home.filePath("data")));
  setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setApplicationName("FragMesh");
  ViewerTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "ViewerTest.moc"
