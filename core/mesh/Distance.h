#pragma once
/// @file Distance.h
/// How far apart two triangle surfaces are: symmetric Hausdorff and mean distance, used to
/// compare a FragMesh mesh with the Marching Cubes surface of the same fragment.
#include "core/mesh/TriangleSoup.h"

#include <cstdint>
#include <span>

namespace fm {

/// A surface as plain arrays (indices into positions, mm).
struct SurfaceView {
  std::span<const Vec3> positions;
  std::span<const Triangle> triangles;
};

struct DistanceOptions {
  std::size_t samples = 100000;   ///< area-weighted random points per surface, besides its vertices
  std::uint64_t seed = 20240601;  ///< fixed seed: the same inputs always give the same numbers
};

struct DistanceReport {
  double hausdorffMm = 0;  ///< max(maxAToBMm, maxBToAMm)
  double meanMm = 0;       ///< mean over the samples of both surfaces
  double maxAToBMm = 0;    ///< largest distance from a sample of A to surface B
  double maxBToAMm = 0;
  double meanAToBMm = 0;
  double meanBToAMm = 0;
  Vec3 farthestOnA = Vec3::Zero();  ///< the sample of A farthest from B (at maxAToBMm)
  Vec3 farthestOnB = Vec3::Zero();  ///< the sample of B farthest from A (at maxBToAMm)
  std::size_t samplesA = 0;         ///< points measured on A (vertices + random samples)
  std::size_t samplesB = 0;
};

/// Measures @p a against @p b: every vertex used by a triangle and `options.samples` points
/// drawn uniformly by area on each surface, each measured by its exact distance to the closest
/// point of the other surface. The Hausdorff distance is therefore a lower bound of the true one
/// that converges as samples grow; it is exact for the vertices.
/// Preconditions: both surfaces have at least one triangle; indices are in range.
/// @throws InputError when a surface has no triangle.
DistanceReport surfaceDistance(const SurfaceView& a, const SurfaceView& b,
                               const DistanceOptions& options = {});

}  // namespace fm
