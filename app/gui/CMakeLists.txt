# The viewer's About dialog shows the same version text as `fragmesh-cli --version` (plus Qt,
# whose headers this library sees): one Version.cpp, compiled here a second time with Qt.
find_package(Qt6 REQUIRED COMPONENTS Core)
find_package(VTK REQUIRED COMPONENTS CommonCore)
add_library(fragmesh_gui_version STATIC ${PROJECT_SOURCE_DIR}/app/cli/Version.cpp)
target_include_directories(fragmesh_gui_version PUBLIC ${PROJECT_SOURCE_DIR}
  PRIVATE ${PROJECT_BINARY_DIR}/app/cli/generated)
target_include_directories(fragmesh_gui_version SYSTEM PRIVATE ${FRAGMESH_GDCM_INCLUDE_DIR})
target_link_libraries(fragmesh_gui_version PUBLIC fragmesh::imaging VTK::CommonCore OpenMeshCore
  Qt6::Core)
target_compile_definitions(fragmesh_gui_version PRIVATE FRAGMESH_VERSION="${PROJECT_VERSION}")
fragmesh_configure_target(fragmesh_gui_version)

add_executable(fragmesh main.cpp)
target_link_libraries(fragmesh PRIVATE fragmesh::ui fragmesh_gui_version)
target_compile_definitions(fragmesh PRIVATE FRAGMESH_VERSION="${PROJECT_VERSION}")
fragmesh_configure_target(fragmesh)
vtk_module_autoinit(TARGETS fragmesh MODULES ${VTK_LIBRARIES})
