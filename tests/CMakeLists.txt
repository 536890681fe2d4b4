find_package(GTest REQUIRED)
include(GoogleTest)

# fragmesh_add_test(name SOURCES ... LINKS ... [LABELS ...]): one GoogleTest binary, its tests
# registered with CTest one by one. FRAGMESH_DATA_DIR points at ../shared/data.
function(fragmesh_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINKS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LINKS} GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE FRAGMESH_DATA_DIR="${FRAGMESH_DATA_DIR}"
    FRAGMESH_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  fragmesh_configure_target(${name})
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

fragmesh_add_test(test_geometry
  SOURCES geometry/InclusionTestTest.cpp geometry/SimplifyTest.cpp geometry/PointCloudTest.cpp
  LINKS fragmesh::geometry LABELS unit)

# The engine's tests build with no imaging or GUI stack; the rest need ITK (and Qt/VTK).
set(test_dirs phantom tetratree patches sewing mesh fuzz)
if(FRAGMESH_BUILD_IMAGING)
  list(APPEND test_dirs imaging pipeline cli)
endif()
if(FRAGMESH_BUILD_IMAGING AND FRAGMESH_BUILD_GUI)
  list(APPEND test_dirs ui)
endif()
foreach(dir ${test_dirs})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
if(FRAGMESH_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
