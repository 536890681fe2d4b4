#pragma once
/// @file ContourHarness.h
/// The fuzz_contours target's body (engine only: no ITK, VTK or Qt).
#include "tests/fuzz/Harness.h"

namespace fm::fuzz {

/// Decodes @p bytes as a contour set (ContourInput.h) and runs the meshing engine on it as the
/// pipeline does (makePointCloud, meshFragment, validate), then checks the engine's promises:
/// every vertex a contour point, every triangle on three distinct points, no half-edge or vertex
/// triple used twice (the manifold guard), the step log replaying the soup, the counts matching
/// the log, and no boundary edge when the report says no loop was left open.
/// @throws InvariantViolation naming the broken promise
Outcome meshContourBytes(std::span<const std::uint8_t> bytes);

}  // namespace fm::fuzz
