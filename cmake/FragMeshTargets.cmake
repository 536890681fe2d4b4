# Common settings for every FragMesh target: strict warnings and optional sanitizers.
# Third-party headers come in through imported targets, which CMake marks SYSTEM, so
# -Werror applies to our code only.
function(fragmesh_configure_target target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
    -Wno-deprecated-enum-enum-conversion)
  if(FRAGMESH_STRICT)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(FRAGMESH_SANITIZER)
    target_compile_options(${target} PRIVATE -fsanitize=${FRAGMESH_SANITIZER} -fno-omit-frame-pointer
      -fno-sanitize-recover=all)
    if(FRAGMESH_BUILD_IMAGING)
      # ITK's header code instantiated in our translation units offsets a null pointer (its
      # ScanlineFilterCommon iterates over an image it never allocates; tests/sanitizers/ubsan.supp
      # says more). A runtime suppression cannot stop a non-recoverable check from aborting, so this
      # one check is made recoverable; scripts/test-sanitizers.sh runs with halt_on_error=1, so any
      # report the suppression file does not name still ends the test.
      target_compile_options(${target} PRIVATE -fsanitize-recover=pointer-overflow)
    endif()
    target_link_options(${target} PRIVATE -fsanitize=${FRAGMESH_SANITIZER})
    # GCC 12's -Wmaybe-uninitialized gives false positives once sanitizer instrumentation is
    # inlined into third-party templates (OpenMesh's vectors); the sanitizers check this at run time.
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
endfunction()

# fragmesh_add_library(name SOURCES ... LINKS ...): a static library fragmesh_<name>
# with alias fragmesh::<name>, whose public include root is the source tree (#include "core/...").
function(fragmesh_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINKS" ${ARGN})
  add_library(fragmesh_${name} STATIC ${ARG_SOURCES})
  add_library(fragmesh::${name} ALIAS fragmesh_${name})
  target_include_directories(fragmesh_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(fragmesh_${name} PUBLIC ${ARG_LINKS})
  fragmesh_configure_target(fragmesh_${name})
endfunction()
