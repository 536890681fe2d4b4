# The viewer: Qt6 Widgets + VTK, the only place that includes Qt. Debian's VTK Qt module
# (VTK::GUISupportQt) is built against Qt5, so it is never linked: VtkWidget hosts VTK itself.
find_package(Qt6 REQUIRED COMPONENTS Widgets OpenGLWidgets)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel CommonColor FiltersCore
  FiltersSources FiltersGeneral InteractionStyle RenderingCore RenderingOpenGL2 RenderingUI
  RenderingFreeType RenderingAnnotation)

fragmesh_add_library(ui
  SOURCES
    AboutDialog.cpp
    Autosave.cpp
    ContourCrossings.cpp
    Controller.cpp
    Document.cpp
    FragmentTable.cpp
    HuHistogram.cpp
    Isolation.cpp
    LayerPanel.cpp
    MainWindow.cpp
    MeshExport.cpp
    MeshView.cpp
    RecentFiles.cpp
    SceneData.cpp
    SeriesChooser.cpp
    SliceView.cpp
    SurfaceFormat.cpp
    TuningPanel.cpp
    VtkWidget.cpp
    Workspace.cpp
  LINKS fragmesh::pipeline fragmesh::compare fragmesh::mesh Qt6::Widgets Qt6::OpenGLWidgets
    ${VTK_LIBRARIES} nlohmann_json::nlohmann_json)
set_target_properties(fragmesh_ui PROPERTIES AUTOMOC ON)
vtk_module_autoinit(TARGETS fragmesh_ui MODULES ${VTK_LIBRARIES})
