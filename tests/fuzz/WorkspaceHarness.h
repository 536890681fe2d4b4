#pragma once
/// @file WorkspaceHarness.h
/// The fuzz_workspace target's body (needs the parameter table, hence the imaging headers).
#include "tests/fuzz/Harness.h"

namespace fm::fuzz {

/// Loads @p bytes as a workspace file, as the viewer does (ui/Workspace.cpp's loadWorkspace),
/// then checks that every option lies in its parameter's range and that saving and loading the
/// result gives it back unchanged.
/// @throws InvariantViolation naming the broken promise
Outcome loadWorkspaceBytes(std::span<const std::uint8_t> bytes);

}  // namespace fm::fuzz
