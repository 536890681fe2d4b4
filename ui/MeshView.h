#pragma once
/// @file MeshView.h
/// The 3D view: the layers of every stage for each fragment piece (contour points by leaf cone,
/// enveloping tetrahedra at a level, per-cone patches, the sewing replay, the final meshes, the
/// marching-cubes reference), and cone picking with isolation. It redraws from the document when a
/// run finishes and keeps what it drew while the next one runs.
#include "core/compare/MarchingCubes.h"
#include "core/tetratree/TetraTree.h"
#include "ui/Document.h"

#include <QWidget>

#include <vtkSmartPointer.h>

#include <array>
#include <memory>
#include <optional>
#include <vector>

class QThread;
class vtkActor;
class vtkPolyData;

namespace fm::ui {

class VtkWidget;

enum class Layer { Points, Cones, Patches, Sewing, Mesh, MarchingCubes };
inline constexpr std::size_t kLayerCount = 6;
const char* toString(Layer layer);

/// A picked cone: the piece and the leaf under the click.
struct ConeSelection {
  int piece = -1;
  NodeId leaf = kNoNode;
};

/// Both surfaces' numbers, for the comparison table.
struct McNumbers {
  std::size_t oursTriangles = 0, oursVertices = 0, mcTriangles = 0, mcVertices = 0;
  double oursVolumeMm3 = 0, mcVolumeMm3 = 0, mcSeconds = 0;
};

class MeshView : public QWidget {
  Q_OBJECT

 public:
  explicit MeshView(Document& document, QWidget* parent = nullptr);
  ~MeshView() override;

  VtkWidget* vtkWidget() const { return vtk_; }

  void setLayerVisible(Layer layer, bool visible);
  bool layerVisible(Layer layer) const { return layers_[std::size_t(layer)]; }
  /// Level of the enveloping tetrahedra shown (1 = the root cones .. the deepest tree depth).
  void setConeLevel(int level);
  int coneLevel() const { return coneLevel_; }
  int maxConeLevel() const;
  /// Sewing replay of the current piece: step s shows soup triangles [0, steps[s].end), the
  /// triangles of step s highlighted.
  void setSewingStep(int step);
  int sewingStep() const { return sewingStep_; }
  int sewingStepCount() const;
  /// Triangles of the replay at the current step (shown or not) and that step's kind.
  std::size_t replayTriangles() const { return sewingShown_; }
  QString replayStepKind() const;
  /// Triangles (or points) a layer shows now, summed over the pieces drawn.
  std::size_t shownCount(Layer layer) const;

  /// Picks at display coordinates (VTK's, origin bottom left): the cone of the visible surface
  /// point under (x, y). Returns false when nothing was hit.
  bool pickAt(int x, int y);
  /// Selects a cone directly (what a pick does after hitting @p piece in @p leaf).
  void selectCone(int piece, NodeId leaf);
  const std::optional<ConeSelection>& selection() const { return selection_; }
  /// The node the selection stands for: the picked leaf, widened @p lod levels up.
  NodeId selectedNode() const;
  void setLod(int levelsUp);
  int lod() const { return lod_; }
  /// Shows only the selected cone's triangles of the final mesh (the rest hidden).
  void setIsolate(bool isolate);
  bool isolate() const { return isolate_; }
  /// Soup triangle indices the isolated mesh shows.
  const std::vector<std::size_t>& isolated() const { return isolated_; }
  /// Places the marching-cubes surface beside ours (else over it, translucent).
  void setMcBeside(bool beside);
  /// The comparison of the current piece; nullopt while marching cubes still runs (it runs in a
  /// worker thread, started by showing the layer or by asking for the numbers; mcChanged()
  /// announces the result).
  std::optional<McNumbers> mcNumbers();
  /// True while the marching-cubes worker runs.
  bool mcPending() const { return mcWorker_ != nullptr; }

  /// The standard view: from the front (anterior, -y in LPS), head up, fitting what is shown.
  void resetCamera();
  void render();

 signals:
  void selectionChanged();
  void replayChanged();
  void mcChanged();

 private:
  struct PieceActors {
    vtkSmartPointer<vtkActor> points, cones, patches, mesh, mc;
    std::optional<McSurface> mcSurface;
    Vec3 center = Vec3::Zero();
    double width = 0;
  };
  void rebuild();
  void rebuildCones();
  void rebuildReplay();
  void rebuildSelection();
  /// Starts marching cubes in a worker for the pieces that have no surface yet.
  void ensureMc();
  void mcFinished();
  void updateVisibility();
  vtkSmartPointer<vtkActor> addActor(vtkPolyData* polys);
  void setData(vtkActor* actor, vtkPolyData* polys);

  Document& document_;
  VtkWidget* vtk_;
  std::array<bool, kLayerCount> layers_{false, false, false, false, true, false};
  std::vector<PieceActors> pieces_;
  vtkSmartPointer<vtkActor> sewing_;
  vtkSmartPointer<vtkActor> highlight_;
  int coneLevel_ = 1;
  int sewingStep_ = -1;
  std::size_t sewingShown_ = 0;
  std::optional<ConeSelection> selection_;
  int lod_ = 0;
  bool isolate_ = false;
  std::vector<std::size_t> isolated_;
  bool mcBeside_ = true;
  QThread* mcWorker_ = nullptr;
  /// Bumped by every rebuild: a marching-cubes result of an older generation is dropped.
  int generation_ = 0;
  int mcGeneration_ = 0;
  std::shared_ptr<std::vector<std::pair<std::size_t, McSurface>>> mcResults_;
  bool cameraSet_ = false;
};

}  // namespace fm::ui
