/// @file FuzzWorkspace.cpp
/// libFuzzer entry: arbitrary bytes as a workspace file through the viewer's loader.
#include "tests/fuzz/WorkspaceHarness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fm::fuzz::loadWorkspaceBytes({data, size});
  return 0;
}
