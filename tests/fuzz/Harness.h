#pragma once
/// @file Harness.h
/// What the fuzz targets share. Each target runs one function on one input (ContourHarness.h,
/// WorkspaceHarness.h). The libFuzzer entry points (FuzzContours.cpp,
/// FuzzWorkspace.cpp) and the CTest replay of the corpus and the regressions (ReplayTest.cpp)
/// call these same functions, so a crash found by fuzzing replays in the normal build.
///
/// Rejected input (fm::Error: InputError, IoError, ...) is an outcome, not a failure. A broken
/// invariant throws InvariantViolation, which is not an fm::Error: the fuzzer lets it escape
/// (std::terminate, a crash libFuzzer records) and the replay test reports it.
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>

namespace fm::fuzz {

enum class Outcome {
  Accepted,  ///< meshed / loaded, and every invariant held
  Rejected,  ///< an fm::Error naming the problem
};

class InvariantViolation : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

/// A one-word name of @p outcome, for the replay test's messages.
inline std::string toString(Outcome outcome) {
  return outcome == Outcome::Accepted ? "accepted" : "rejected";
}

}  // namespace fm::fuzz
