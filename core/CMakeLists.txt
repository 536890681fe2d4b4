# Dependency direction (a violation is a link error, not a review comment):
#   geometry   <- std, Eigen            (the data model every stage shares)
#   phantom    <- geometry              (synthetic CT volumes, no ITK)
#   mesh       <- geometry, OpenMesh, oneTBB (mesh types, validators, export)
#   tetratree  <- geometry, nanoflann
#   patches    <- tetratree, mesh
#   sewing     <- patches, mesh
#   imaging    <- geometry, ITK         (the only ITK user in core)
#   pipeline   <- imaging + the engine
#   compare    <- imaging, mesh, VTK    (the marching-cubes reference)
# Qt never appears in core/; VTK only in compare/.
add_subdirectory(geometry)
foreach(stage phantom mesh tetratree patches sewing)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()
if(FRAGMESH_BUILD_IMAGING)
  add_subdirectory(imaging)
  add_subdirectory(pipeline)
  add_subdirectory(compare)
endif()
