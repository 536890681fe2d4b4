cmake_minimum_required(VERSION 3.25)
# C is required too: ITK's config loads HDF5 and Debian's VTK loads MPI, both need it.
project(FragMesh VERSION 0.1.0
  DESCRIPTION "Compact, honest triangle meshes of bone fragments from CT"
  LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(FRAGMESH_STRICT "Treat warnings as errors on FragMesh targets" ON)
set(FRAGMESH_SANITIZER "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
option(FRAGMESH_BUILD_IMAGING "Build the ITK imaging stage, the CLI and its tests" ON)
option(FRAGMESH_BUILD_GUI "Build the Qt6 + VTK viewer" ON)
option(FRAGMESH_BUILD_TESTS "Build the tests" ON)
option(FRAGMESH_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(FRAGMESH_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(FragMeshTargets)

# One Eigen in every binary. ITK 5.2 on Debian bundles Eigen 3.3.9 under its own include folder
# (namespace not mangled) and its headers include it; a translation unit that also includes the
# system's Eigen 3.4 does not compile, and two versions in one binary break the ODR. ITK documents
# reusing its internal copy; FragMesh does so, and names it Eigen3::Eigen for every target.
find_path(FRAGMESH_EIGEN_INCLUDE_DIR Eigen/Core PATHS /usr/include/ITK-5.2/itkeigen NO_DEFAULT_PATH)
if(NOT FRAGMESH_EIGEN_INCLUDE_DIR)
  message(FATAL_ERROR "ITK's bundled Eigen (/usr/include/ITK-5.2/itkeigen) not found: "
    "run scripts/install-deps.sh (package libinsighttoolkit5-dev)")
endif()
add_library(Eigen3::Eigen INTERFACE IMPORTED)
target_include_directories(Eigen3::Eigen SYSTEM INTERFACE ${FRAGMESH_EIGEN_INCLUDE_DIR})
find_package(OpenMesh REQUIRED)
find_package(nanoflann REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# oneTBB spreads the independent work within one piece (its cones' patches, its slice pairs, its
# validators) over the cores; its work stealing shares them with pieces meshed in parallel.
find_package(TBB REQUIRED)
# Header-only: boost::container::small_vector keeps the sewing guard's short per-vertex lists in
# place instead of a heap block each.
find_package(Boost 1.74 REQUIRED)

# Where the real CT data of ../shared/data lives; tests that need it skip when it is absent.
set(FRAGMESH_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data" CACHE PATH "Folder of the real CT test data")

if(FRAGMESH_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FRAGMESH_BUILD_FUZZERS needs clang (libFuzzer): configure with "
      "-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  # Coverage feedback for every FragMesh library, and the engine's asserts kept on: an assert
  # that fires is a finding, not something NDEBUG should hide. Eigen's own index checks stay
  # off: traced by the fuzzer's comparison hooks they took most of each run.
  add_compile_options(-fsanitize=fuzzer-no-link -UNDEBUG -DEIGEN_NO_DEBUG)
endif()

add_subdirectory(core)
if(FRAGMESH_BUILD_IMAGING AND FRAGMESH_BUILD_GUI)
  add_subdirectory(ui)
endif()
if(FRAGMESH_BUILD_IMAGING)
  add_subdirectory(app)
endif()
add_subdirectory(packaging)
if(FRAGMESH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
elseif(FRAGMESH_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
