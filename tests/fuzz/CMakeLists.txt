# Fuzzing (docs/architecture.md, "Fuzzing"). The harness libraries hold each target's body; the
# libFuzzer programs (FRAGMESH_BUILD_FUZZERS, clang) and the CTest replay of the corpus and the
# regressions (the normal build) both call it.
fragmesh_add_library(fuzz_contours_harness
  SOURCES ContourInput.cpp ContourHarness.cpp
  LINKS fragmesh::sewing fragmesh::mesh)

# The workspace loader lives in ui/ but includes no Qt: the harness compiles its source itself
# rather than link the Qt/VTK ui library. Its option structs come with the imaging headers. In
# the normal build it links the pipeline (the parameter table). In the clang fuzz build (no
# imaging: Debian's ITK headers refuse clang) it compiles the parameter table too, with
# itk_stub/ standing in for the one ITK header those structs' headers include.
if(TARGET fragmesh_pipeline)
  fragmesh_add_library(fuzz_workspace_harness
    SOURCES WorkspaceHarness.cpp ${PROJECT_SOURCE_DIR}/ui/Workspace.cpp
    LINKS fragmesh::pipeline nlohmann_json::nlohmann_json)
elseif(FRAGMESH_BUILD_FUZZERS)
  fragmesh_add_library(fuzz_workspace_harness
    SOURCES WorkspaceHarness.cpp ${PROJECT_SOURCE_DIR}/ui/Workspace.cpp
      ${PROJECT_SOURCE_DIR}/core/pipeline/Parameters.cpp
    LINKS fragmesh::geometry nlohmann_json::nlohmann_json)
  target_include_directories(fragmesh_fuzz_workspace_harness BEFORE PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR}/itk_stub)
endif()

if(FRAGMESH_BUILD_FUZZERS)
  function(fragmesh_add_fuzzer name source harness)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE ${harness})
    fragmesh_configure_target(${name})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  endfunction()
  fragmesh_add_fuzzer(fuzz_contours FuzzContours.cpp fragmesh::fuzz_contours_harness)
  if(TARGET fragmesh_fuzz_workspace_harness)
    fragmesh_add_fuzzer(fuzz_workspace FuzzWorkspace.cpp fragmesh::fuzz_workspace_harness)
  endif()
endif()

if(COMMAND fragmesh_add_test)
  set(replay_links fragmesh::fuzz_contours_harness)
  if(TARGET fragmesh_fuzz_workspace_harness)
    list(APPEND replay_links fragmesh::fuzz_workspace_harness)
  endif()
  fragmesh_add_test(test_fuzz_replay SOURCES ReplayTest.cpp LINKS ${replay_links} LABELS unit)
  target_compile_definitions(test_fuzz_replay PRIVATE
    FRAGMESH_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    FRAGMESH_FUZZ_WORKSPACE=$<TARGET_EXISTS:fragmesh_fuzz_workspace_harness>)
endif()
