#pragma once
/// @file MainWindow.h
/// The viewer's main window: menus (open, examples, export, screenshot, workspace), the 3D view
/// and the slice view side by side, the study info and fragment list on the left, the layer
/// controls and the tuning panel on the right, progress and cancel in the status bar.
#include "ui/Controller.h"
#include "ui/Document.h"
#include "ui/Workspace.h"

#include <QMainWindow>

#include <filesystem>

class QLabel;
class QMenu;
class QProgressBar;
class QPushButton;

namespace fm::ui {

class AboutDialog;
class Autosave;
class FragmentTable;
class HuHistogram;
class LayerPanel;
class MeshView;
class SliceView;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  Document& document() { return document_; }
  Controller& controller() { return *controller_; }
  MeshView& meshView() { return *meshView_; }
  SliceView& sliceView() { return *sliceView_; }
  LayerPanel& layerPanel() { return *layerPanel_; }
  FragmentTable& fragmentTable() { return *fragments_; }
  HuHistogram& histogram() { return *histogram_; }

  /// Saves a screenshot of the patella-style tour: one PNG per mode into @p folder.
  void saveModeScreenshots(const std::filesystem::path& folder);
  /// Opens a study the way File ▸ Open does: a DICOM folder with several series asks which one
  /// (SeriesChooser). Returns false when the user cancelled the choice.
  bool openPath(const QString& path, const QString& labels = {});
  /// The session as a workspace: input, options, camera, layers.
  Workspace currentWorkspace() const;
  void saveWorkspaceTo(const std::filesystem::path& path);
  void loadWorkspaceFrom(const std::filesystem::path& path);

  Autosave& autosave() { return *autosave_; }
  /// When a crashed session left an autosave, asks whether to restore it (the newest), then
  /// removes the crashed sessions' autosaves. FRAGMESH_RECOVERY=restore or =discard answers
  /// without asking; with FRAGMESH_NO_DIALOGS and no answer the files stay for the next start.
  void offerRecovery();

  /// The build's version text for Help ▸ About (fm::versionText: version, commit, libraries).
  void setVersionText(const QString& text) { versionText_ = text; }
  /// Shows the About dialog without blocking (deleted when closed) and returns it.
  AboutDialog* showAbout();

 protected:
  /// A DICOM folder or a volume file dropped on the window opens as the study.
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void buildMenus();
  void fillRecentMenu();
  QWidget* buildSlicePane();
  void openDicomFolder();
  void openVolumeFile();
  void openLabelMap();
  void exportMeshes();
  void saveScreenshot();
  void updateStudyInfo();
  void showError(const QString& title, const QString& message);

  Document document_;
  Controller* controller_;
  MeshView* meshView_;
  SliceView* sliceView_;
  HuHistogram* histogram_;
  LayerPanel* layerPanel_;
  FragmentTable* fragments_;
  QLabel* studyInfo_;
  QLabel* status_;
  QProgressBar* progress_;
  QPushButton* cancel_;
  QMenu* recent_ = nullptr;
  Autosave* autosave_;
  QString versionText_;
};

}  // namespace fm::ui
