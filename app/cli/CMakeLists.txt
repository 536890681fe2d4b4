find_package(CLI11 REQUIRED)
add_executable(fragmesh-cli main.cpp BenchCommand.cpp Commands.cpp MeshCommand.cpp ParameterFlags.cpp Version.cpp)
target_link_libraries(fragmesh-cli PRIVATE fragmesh::pipeline fragmesh::compare fragmesh::phantom CLI11::CLI11
  nlohmann_json::nlohmann_json)
target_compile_definitions(fragmesh-cli PRIVATE FRAGMESH_VERSION="${PROJECT_VERSION}")
fragmesh_configure_target(fragmesh-cli)

# --version names the commit: `git rev-parse` at configure time, "unknown" in a tarball without
# .git (also one unpacked inside another repository: the top level must be this project's).
# A new commit re-runs the configure step (HEAD and the branch ref are configure inputs).
set(FRAGMESH_GIT_COMMIT unknown)
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --show-toplevel --short HEAD
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE out RESULT_VARIABLE rc
    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  string(REPLACE "\n" ";" out "${out}")
  list(LENGTH out n)
  if(rc EQUAL 0 AND n EQUAL 2)
    list(GET out 0 top)
    list(GET out 1 commit)
    file(REAL_PATH "${top}" top)
    file(REAL_PATH "${PROJECT_SOURCE_DIR}" src)
  endif()
  if(rc EQUAL 0 AND n EQUAL 2 AND top STREQUAL src)
    set(FRAGMESH_GIT_COMMIT ${commit})
    execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --absolute-git-dir
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE gitdir OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    execute_process(COMMAND ${GIT_EXECUTABLE} symbolic-ref -q HEAD
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE ref OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    foreach(f ${gitdir}/HEAD ${gitdir}/${ref} ${gitdir}/packed-refs)
      if(EXISTS ${f} AND NOT IS_DIRECTORY ${f})
        set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${f})
      endif()
    endforeach()
  endif()
endif()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/GitCommit.h
  CONTENT "#pragma once\n#define FRAGMESH_GIT_COMMIT \"@FRAGMESH_GIT_COMMIT@\"\n" @ONLY)
target_include_directories(fragmesh-cli PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# ITK on Debian uses the system GDCM, whose headers are not among ITK's include folders.
find_path(FRAGMESH_GDCM_INCLUDE_DIR gdcmVersion.h PATH_SUFFIXES gdcm-3.0 REQUIRED)
target_include_directories(fragmesh-cli SYSTEM PRIVATE ${FRAGMESH_GDCM_INCLUDE_DIR})

install(TARGETS fragmesh-cli RUNTIME DESTINATION bin)
