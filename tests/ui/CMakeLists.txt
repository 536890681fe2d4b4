# Viewer tests (QTest), run under X: each one through run-with-display.sh, which starts Xvfb when
# DISPLAY is unset (scripts/test.sh also wraps ctest in xvfb-run).
find_package(Qt6 REQUIRED COMPONENTS Test)
add_executable(test_ui ViewerTest.cpp DicomFolder.cpp ImageCompare.cpp)
target_link_libraries(test_ui PRIVATE fragmesh::ui fragmesh_gui_version Qt6::Test)
target_compile_definitions(test_ui PRIVATE
  FRAGMESH_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/baselines"
  FRAGMESH_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  FRAGMESH_VERSION="${PROJECT_VERSION}"
  FRAGMESH_GUI_BINARY="$<TARGET_FILE:fragmesh>")
# The crash-recovery test kills a real viewer.
add_dependencies(test_ui fragmesh)
set_target_properties(test_ui PROPERTIES AUTOMOC ON)
fragmesh_configure_target(test_ui)
vtk_module_autoinit(TARGETS test_ui MODULES ${VTK_LIBRARIES})

set(ui_tests openPatella sewingReplayEnd sewingThresholdReRunsOnlySewing pickIsolatesCone
  badInputKeepsResults runKeepsGuiResponsive workspaceRoundTrip exportAll imageSlices imageConesLevel1 imagePatches imageMesh aboutShowsVersions
  seriesChooserDefaultsToLargest dicomFolderChoosesSeries recentFilesOrderAndDedupe dropOpensStudy
  planeCrossingsOnHandMadeContours coronalContoursOnMaskBoundary imageSlicesCoronal
  histogramDragSetsThreshold marchingCubesOffGuiThread workspaceRefusesCorruptAndFuture
  autosaveWritesWhenChanged crashRecoveryRestoresSession)
foreach(t ${ui_tests})
  add_test(NAME ui.${t}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-with-display.sh $<TARGET_FILE:test_ui> ${t})
  set_tests_properties(ui.${t} PROPERTIES LABELS gui TIMEOUT 300
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;FRAGMESH_NO_DIALOGS=1;LIBGL_ALWAYS_SOFTWARE=1")
endforeach()
