#include "ui/MeshView.h"

#include "ui/Isolation.h"
#include "ui/SceneData.h"
#include "ui/VtkWidget.h"

#include "core/imaging/ImageTypes.h"

#include <QThread>
#include <QVBoxLayout>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellPicker.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <numeric>

namespace fm::ui {
namespace {

/// Smooth vertex normals: flat shading of slice-to-slice strips shows every slab as a band.
vtkSmartPointer<vtkPolyData> smooth(vtkPolyData* surface) {
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(surface);
  normals->SplittingOff();
  normals->ConsistencyOff();  // the soup is oriented already; a non-manifold one must stay as is
  normals->ComputeCellNormalsOff();
  normals->Update();
  return normals->GetOutput();
}

}  // namespace

const char* toString(Layer layer) {
  switch (layer) {
    case Layer::Points:
      return "contour points";
    case Layer::Cones:
      return "tetra-cones";
    case Layer::Patches:
      return "patches";
    case Layer::Sewing:
      return "sewing replay";
    case Layer::Mesh:
      return "final mesh";
    case Layer::MarchingCubes:
      return "marching cubes";
  }
  return "";
}

MeshView::MeshView(Document& document, QWidget* parent)
    : QWidget(parent), document_(document), vtk_(new VtkWidget(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(vtk_);
  setMinimumSize(320, 240);
  vtk_->renderer()->SetBackground(0.11, 0.12, 0.15);
  vtk_->renderer()->SetBackground2(0.28, 0.30, 0.36);
  vtk_->renderer()->GradientBackgroundOn();
  sewing_ = addActor(vtkSmartPointer<vtkPolyData>::New());
  highlight_ = addActor(vtkSmartPointer<vtkPolyData>::New());
  highlight_->GetProperty()->SetRepresentationToWireframe();
  highlight_->GetProperty()->SetLineWidth(3);
  highlight_->GetProperty()->LightingOff();
  highlight_->PickableOff();

  connect(&document_, &Document::resultsChanged, this, &MeshView::rebuild);
  connect(&document_, &Document::styleChanged, this, [this](std::size_t piece) {
    if (piece < pieces_.size() && !document_.busy()) {
      const QColor c = document_.style(piece).color;
      pieces_[piece].mesh->GetProperty()->SetColor(c.redF(), c.greenF(), c.blueF());
      if (!isolate_) rebuildSelection();
    }
    updateVisibility();
  });
  connect(&document_, &Document::currentPieceChanged, this, [this] {
    sewingStep_ = sewingStepCount() - 1;
    rebuildReplay();
    emit replayChanged();
    emit mcChanged();
  });
  connect(&document_, &Document::studyChanged, this, [this] { cameraSet_ = false; });
  connect(vtk_, &VtkWidget::clicked, this, [this](int x, int y) { pickAt(x, y); });
}

MeshView::~MeshView() {
  // The worker only reads its own copies of the masks; it has to finish before they go.
  if (mcWorker_) mcWorker_->wait();
}

vtkSmartPointer<vtkActor> MeshView::addActor(vtkPolyData* polys) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(polys);
  mapper->SetScalarModeToUseCellData();
  // Colours are RGB bytes, not values to map through a lookup table.
  mapper->SetColorModeToDirectScalars();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  vtk_->renderer()->AddActor(actor);
  return actor;
}

void MeshView::setData(vtkActor* actor, vtkPolyData* polys) {
  static_cast<vtkPolyDataMapper*>(actor->GetMapper())->SetInputData(polys);
}

void MeshView::rebuild() {
  for (PieceActors& p : pieces_) {
    for (vtkActor* a : {p.points.Get(), p.cones.Get(), p.patches.Get(), p.mesh.Get(), p.mc.Get()})
      if (a) vtk_->renderer()->RemoveActor(a);
  }
  pieces_.clear();
  ++generation_;
  const Pipeline& pipeline = document_.pipeline();
  for (std::size_t i = 0; i < pipeline.pieces().size(); ++i) {
    const FragmentMesher& piece = *pipeline.pieces()[i];
    PieceActors a;
    a.points = addActor(pointsByLeaf(piece));
    static_cast<vtkPolyDataMapper*>(a.points->GetMapper())->SetScalarModeToUsePointData();
    a.points->GetProperty()->SetPointSize(3);
    a.points->GetProperty()->LightingOff();
    a.points->PickableOff();
    a.cones = addActor(vtkSmartPointer<vtkPolyData>::New());
    a.cones->GetProperty()->SetOpacity(0.35);
    a.cones->GetProperty()->EdgeVisibilityOn();
    a.cones->GetProperty()->SetEdgeColor(0.95, 0.95, 0.95);
    a.cones->PickableOff();
    a.patches = addActor(smooth(patchTriangles(piece)));
    a.patches->GetProperty()->BackfaceCullingOff();
    std::vector<std::size_t> all(piece.sewing().soup.size());
    std::iota(all.begin(), all.end(), std::size_t{0});
    a.mesh =
        addActor(soupTriangles(piece.cloud(), piece.sewing().soup, all, QColor(230, 220, 200)));
    // The mesh takes its fragment's colour from the actor, so recolouring needs no rebuild.
    a.mesh->GetMapper()->ScalarVisibilityOff();
    const QColor c = document_.style(i).color;
    a.mesh->GetProperty()->SetColor(c.redF(), c.greenF(), c.blueF());
    a.mesh->GetProperty()->SetSpecular(0.2);
    double b[6];
    a.mesh->GetBounds(b);
    a.center = Vec3((b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2);
    a.width = b[1] - b[0];
    pieces_.push_back(std::move(a));
  }
  coneLevel_ = std::clamp(coneLevel_, 1, std::max(1, maxConeLevel()));
  rebuildCones();
  sewingStep_ = sewingStepCount() - 1;
  rebuildReplay();
  if (selection_ && std::size_t(selection_->piece) >= pieces_.size()) selection_.reset();
  if (selection_) {
    const TetraTree& tree = pipeline.pieces()[std::size_t(selection_->piece)]->tree();
    if (selection_->leaf >= tree.nodes().size()) selection_.reset();
  }
  rebuildSelection();
  if (layerVisible(Layer::MarchingCubes)) ensureMc();
  updateVisibility();
  if (!cameraSet_) resetCamera();
  cameraSet_ = true;
  emit replayChanged();
  emit selectionChanged();
  emit mcChanged();
  render();
}

int MeshView::maxConeLevel() const {
  if (document_.busy() || !document_.hasResults()) return coneLevel_;
  int depth = 1;
  for (const auto& p : document_.pipeline().pieces()) depth = std::max(depth, p->tree().depth());
  return depth;
}

void MeshView::rebuildCones() {
  const Pipeline& pipeline = document_.pipeline();
  for (std::size_t i = 0; i < pieces_.size(); ++i)
    setData(pieces_[i].cones, conesAtLevel(pipeline.pieces()[i]->tree(), coneLevel_));
}

int MeshView::sewingStepCount() const {
  const int piece = document_.currentPiece();
  if (document_.busy() || piece < 0 || std::size_t(piece) >= pieces_.size()) return 0;
  return int(document_.pipeline().pieces()[std::size_t(piece)]->sewing().steps.size());
}

QString MeshView::replayStepKind() const {
  const int piece = document_.currentPiece();
  if (document_.busy() || piece < 0 || std::size_t(piece) >= pieces_.size() || sewingStep_ < 0)
    return {};
  const SewStep& step =
      document_.pipeline().pieces()[std::size_t(piece)]->sewing().steps[std::size_t(sewingStep_)];
  return QString("%1, level %2").arg(toString(step.kind)).arg(step.level);
}

void MeshView::rebuildReplay() {
  const int piece = document_.currentPiece();
  sewingShown_ = 0;
  if (document_.busy() || piece < 0 || std::size_t(piece) >= pieces_.size() || sewingStep_ < 0) {
    setData(sewing_, vtkSmartPointer<vtkPolyData>::New());
    return;
  }
  const FragmentMesher& m = *document_.pipeline().pieces()[std::size_t(piece)];
  const SewStep& step = m.sewing().steps[std::size_t(sewingStep_)];
  sewingShown_ = std::min(step.end, m.sewing().soup.size());
  setData(sewing_, smooth(soupRange(m.cloud(), m.sewing().soup, 0, step.end, step.begin,
                                    QColor(200, 200, 210), QColor(255, 90, 40))));
}

void MeshView::setLayerVisible(Layer layer, bool visible) {
  layers_[std::size_t(layer)] = visible;
  if (layer == Layer::MarchingCubes && visible) ensureMc();
  updateVisibility();
  render();
}

void MeshView::setConeLevel(int level) {
  if (document_.busy()) return;
  coneLevel_ = std::clamp(level, 1, std::max(1, maxConeLevel()));
  rebuildCones();
  render();
}

void MeshView::setSewingStep(int step) {
  if (document_.busy()) return;
  sewingStep_ = std::clamp(step, sewingStepCount() > 0 ? 0 : -1, sewingStepCount() - 1);
  rebuildReplay();
  emit replayChanged();
  render();
}

std::size_t MeshView::shownCount(Layer layer) const {
  if (!layerVisible(layer)) return 0;
  if (layer == Layer::Sewing) return sewingShown_;
  std::size_t n = 0;
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    const PieceActors& p = pieces_[i];
    vtkActor* a = layer == Layer::Points    ? p.points.Get()
                  : layer == Layer::Cones   ? p.cones.Get()
                  : layer == Layer::Patches ? p.patches.Get()
                  : layer == Layer::Mesh    ? p.mesh.Get()
                                            : p.mc.Get();
    if (!a || !a->GetVisibility()) continue;
    auto* polys = static_cast<vtkPolyData*>(a->GetMapper()->GetInput());
    n +=
        std::size_t(layer == Layer::Points ? polys->GetNumberOfVerts() : polys->GetNumberOfPolys());
  }
  return n;
}

bool MeshView::pickAt(int x, int y) {
  if (document_.busy() || pieces_.empty()) return false;
  vtkNew<vtkCellPicker> picker;
  picker->SetTolerance(0.0005);
  if (!picker->Pick(x, y, 0, vtk_->renderer())) return false;
  vtkActor* actor = picker->GetActor();
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    const PieceActors& p = pieces_[i];
    if (actor != p.mesh.Get() && actor != p.patches.Get() && actor != p.mc.Get() &&
        actor != sewing_.Get())
      continue;
    const std::size_t piece = actor == sewing_.Get() ? std::size_t(document_.currentPiece()) : i;
    double pos[3];
    picker->GetPickPosition(pos);
    Vec3 p3(pos[0], pos[1], pos[2]);
    // The MC surface beside ours is shifted: pick in its own place.
    if (actor == p.mc.Get() && mcBeside_) p3.x() -= 1.2 * p.width;
    const TetraTree& tree = document_.pipeline().pieces()[piece]->tree();
    selectCone(int(piece), tree.leafForDirection(p3 - tree.frame().apex));
    return true;
  }
  return false;
}

void MeshView::selectCone(int piece, NodeId leaf) {
  if (document_.busy() || piece < 0 || std::size_t(piece) >= pieces_.size()) return;
  selection_ = ConeSelection{piece, leaf};
  document_.setCurrentPiece(piece);
  rebuildSelection();
  updateVisibility();
  emit selectionChanged();
  render();
}

NodeId MeshView::selectedNode() const {
  if (!selection_ || document_.busy()) return kNoNode;
  const TetraTree& tree = document_.pipeline().pieces()[std::size_t(selection_->piece)]->tree();
  return ancestorOf(tree, selection_->leaf, lod_);
}

void MeshView::setLod(int levelsUp) {
  lod_ = std::max(0, levelsUp);
  rebuildSelection();
  updateVisibility();
  emit selectionChanged();
  render();
}

void MeshView::setIsolate(bool isolate) {
  isolate_ = isolate;
  rebuildSelection();
  updateVisibility();
  emit selectionChanged();
  render();
}

void MeshView::rebuildSelection() {
  isolated_.clear();
  const NodeId node = selectedNode();
  if (node == kNoNode) {
    setData(highlight_, vtkSmartPointer<vtkPolyData>::New());
  } else {
    const FragmentMesher& m = *document_.pipeline().pieces()[std::size_t(selection_->piece)];
    setData(highlight_, coneTetrahedron(m.tree(), node));
    isolated_ = trianglesOfCone(m.tree(), m.sewing().soup, node);
  }
  // The isolated mesh replaces the selected piece's full mesh while isolation is on.
  const Pipeline& pipeline = document_.pipeline();
  for (std::size_t i = 0; i < pieces_.size() && !document_.busy(); ++i) {
    const FragmentMesher& m = *pipeline.pieces()[i];
    const bool isolated = isolate_ && node != kNoNode && int(i) == selection_->piece;
    std::vector<std::size_t> which;
    if (isolated) {
      which = isolated_;
    } else {
      which.resize(m.sewing().soup.size());
      std::iota(which.begin(), which.end(), std::size_t{0});
    }
    setData(pieces_[i].mesh, smooth(soupTriangles(m.cloud(), m.sewing().soup, which, QColor())));
    // Inside faces show through the holes of an isolated cone: light both sides.
    pieces_[i].mesh->GetProperty()->SetBackfaceCulling(false);
  }
}

void MeshView::ensureMc() {
  if (document_.busy() || mcWorker_) return;  // a running worker calls again when it is done
  const Pipeline& pipeline = document_.pipeline();
  if (!pipeline.labels()) return;
  // The masks are shared, never changed in place (a re-run makes new ones), so the worker reads
  // its copies of the pointers while the pipeline moves on.
  std::vector<std::pair<std::size_t, PieceMask>> jobs;
  for (std::size_t i = 0; i < pieces_.size(); ++i)
    if (!pieces_[i].mcSurface) jobs.emplace_back(i, pipeline.mask(i));
  if (jobs.empty()) return;
  const GridFrame frame = gridFrameOf(*pipeline.labels());
  auto results = std::make_shared<std::vector<std::pair<std::size_t, McSurface>>>();
  mcResults_ = results;
  mcGeneration_ = generation_;
  mcWorker_ = QThread::create([jobs = std::move(jobs), frame, results] {
    for (const auto& [piece, mask] : jobs) results->emplace_back(piece, marchingCubes(mask, frame));
  });
  connect(mcWorker_, &QThread::finished, this, &MeshView::mcFinished);
  mcWorker_->start();
  emit mcChanged();  // the table says it is computing
}

void MeshView::mcFinished() {
  mcWorker_->deleteLater();
  mcWorker_ = nullptr;
  const auto results = std::move(mcResults_);
  if (mcGeneration_ != generation_ || document_.busy()) {
    // Results of an older run: the surfaces of the current one are still to be made.
    if (!document_.busy() && layerVisible(Layer::MarchingCubes)) ensureMc();
    emit mcChanged();
    return;
  }
  for (auto& [piece, surface] : *results) {
    PieceActors& p = pieces_[piece];
    p.mcSurface = std::move(surface);
    p.mc = addActor(smooth(mcSurface(*p.mcSurface, QColor(200, 200, 200))));
    p.mc->GetMapper()->ScalarVisibilityOff();
    p.mc->GetProperty()->SetColor(0.82, 0.82, 0.85);
  }
  setMcBeside(mcBeside_);
  updateVisibility();
  emit mcChanged();
  render();
}

void MeshView::setMcBeside(bool beside) {
  mcBeside_ = beside;
  for (PieceActors& p : pieces_) {
    if (!p.mc) continue;
    p.mc->SetPosition(beside ? 1.2 * p.width : 0.0, 0, 0);
    p.mc->GetProperty()->SetOpacity(beside ? 1.0 : 0.35);
  }
  render();
}

std::optional<McNumbers> MeshView::mcNumbers() {
  const int piece = document_.currentPiece();
  if (document_.busy() || piece < 0 || std::size_t(piece) >= pieces_.size()) return std::nullopt;
  const PieceActors& p = pieces_[std::size_t(piece)];
  if (!p.mcSurface) {
    ensureMc();
    return std::nullopt;
  }
  const MeshReport& r = document_.pipeline().pieces()[std::size_t(piece)]->report();
  McNumbers n;
  n.oursTriangles = r.triangles;
  n.oursVertices = r.vertices;
  n.oursVolumeMm3 = r.volumeMm3;
  n.mcTriangles = p.mcSurface->triangles.size();
  n.mcVertices = p.mcSurface->positions.size();
  n.mcSeconds = p.mcSurface->seconds;
  double volume = 0;  // divergence theorem over the outward MC triangles
  for (const Triangle& t : p.mcSurface->triangles) {
    const Vec3& a = p.mcSurface->positions[t[0]];
    volume += a.dot(p.mcSurface->positions[t[1]].cross(p.mcSurface->positions[t[2]])) / 6.0;
  }
  n.mcVolumeMm3 = std::abs(volume);
  return n;
}

void MeshView::updateVisibility() {
  const bool haveStyles = document_.styles().size() == pieces_.size();
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    PieceActors& p = pieces_[i];
    const bool shown = !haveStyles || document_.style(i).visible;
    // While one cone is isolated, the other pieces would hide what isolation is meant to reveal.
    const bool others = isolate_ && selection_ && selection_->piece != int(i);
    p.points->SetVisibility(shown && layerVisible(Layer::Points));
    p.cones->SetVisibility(shown && layerVisible(Layer::Cones));
    p.patches->SetVisibility(shown && layerVisible(Layer::Patches));
    p.mesh->SetVisibility(shown && !others && layerVisible(Layer::Mesh));
    if (p.mc) p.mc->SetVisibility(shown && !others && layerVisible(Layer::MarchingCubes));
  }
  sewing_->SetVisibility(layerVisible(Layer::Sewing));
  highlight_->SetVisibility(selectedNode() != kNoNode);
}

void MeshView::resetCamera() {
  vtkRenderer* r = vtk_->renderer();
  vtkCamera* camera = r->GetActiveCamera();
  // LPS: +y is posterior, +z superior; a surgeon looks at the patient from the front.
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(0, -1, 0);
  camera->SetViewUp(0, 0, 1);
  r->ResetCamera();
  r->ResetCameraClippingRange();
  render();
}

void MeshView::render() {
  vtk_->renderer()->ResetCameraClippingRange();
  vtk_->update();
}

}  // namespace fm::ui
