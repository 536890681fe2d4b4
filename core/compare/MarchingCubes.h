#pragma once
/// @file MarchingCubes.h
/// The reference FragMesh is measured against: VTK's discrete flying edges (marching cubes for
/// label maps) on the same piece mask, in the same process. The only VTK user outside ui/.
#include "core/imaging/ContourExtraction.h"
#include "core/mesh/Distance.h"
#include "core/mesh/TriangleSoup.h"

namespace fm {

struct McSurface {
  std::vector<Vec3> positions;  ///< mm, LPS
  std::vector<Triangle> triangles;
  double seconds = 0;  ///< the VTK filter's own run (the mask copy excluded)
};

/// Discrete flying edges at the piece's boundary (label 1 of its 0/1 mask), in mm.
McSurface marchingCubes(const PieceMask& piece, const GridFrame& frame);

struct McComparison {
  std::size_t triangles = 0;
  std::size_t vertices = 0;
  double seconds = 0;
  double volumeMm3 = 0;     ///< enclosed by the MC surface (outward normals, positive)
  DistanceReport distance;  ///< ours (A) against MC (B), mm
};

/// Runs MC on @p piece and measures our surface against it.
McComparison compareWithMarchingCubes(const PieceMask& piece, const GridFrame& frame,
                                      const SurfaceView& ours, const DistanceOptions& options = {});

}  // namespace fm
