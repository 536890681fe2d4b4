# Marching-cubes reference (VTK). Always pass COMPONENTS: a bare find_package(VTK) on Debian
# looks for Qt5 and fails.
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel FiltersGeneral)
fragmesh_add_library(compare SOURCES MarchingCubes.cpp LINKS fragmesh::imaging fragmesh::mesh ${VTK_LIBRARIES})
