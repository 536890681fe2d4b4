/// @file FuzzContours.cpp
/// libFuzzer entry: arbitrary bytes as a contour set through the meshing engine (ContourInput.h).
#include "tests/fuzz/ContourHarness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fm::fuzz::meshContourBytes({data, size});
  return 0;
}
