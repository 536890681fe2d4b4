/// @file FuzzWorkspace.cpp
/// libFuzzer entry: arbitrary bytes as a workspace file through the viewer's loader.
#include "tests/fuzz/WorkspaceHarness.h"

#include <nlohmann/json.hpp>

#include <sstream>
#include <string>

namespace {

/// Known, reported bugs (regressions/known/fuzz_workspace/top_level_array, format_not_string):
/// loadWorkspace reads "format" before its try block, so valid JSON that is not an object, or an
/// object whose "format" is not a string, escapes as a json::type_error instead of an InputError.
/// Every such input hits it, so the fuzzer skips them to keep looking for other bugs. Remove once
/// ui/Workspace.cpp reads "format" inside its try block.
bool hitsKnownBug(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(data, data + size));
  nlohmann::json j;
  try {
    in >> j;  // as the loader reads it (trailing bytes ignored)
  } catch (const nlohmann::json::exception&) {
    return false;
  }
  return !j.is_object() || (j.contains("format") && !j.at("format").is_string());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (hitsKnownBug(data, size)) return 0;
  fm::fuzz::loadWorkspaceBytes({data, size});
  return 0;
}
