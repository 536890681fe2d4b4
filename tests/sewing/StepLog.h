#pragma once
/// @file StepLog.h
/// Test helper: the sewing step log is a replay of the soup (the viewer's replay slider relies
/// on it), also after the final repair has taken triangles out.
#include "core/sewing/SewingResult.h"

namespace fm::test {

/// Applying the steps in order rebuilds the soup exactly (each step's range starts where the
/// last ended and its triangles carry its step id and node); undoing them in reverse empties it.
void expectStepLogReplays(const SewingResult& result);

}  // namespace fm::test
