#pragma once
/// @file MarchingCubes.h
/// The reference FragMesh is measured against: VTK's discrete flying edges (marching cubes for
/// label maps) on the same piece mask, in the same process. The only VTK user outside ui/.
#include "core/imaging/ContourExtraction.h"
#include "core/mesh/Distance.h"
#include "core/mesh/TriangleSoup.h"

#include <optional>

namespace fm {

struct McSurface {
  std::vector<Vec3> positions;  ///< mm, LPS
  std::vector<Triangle> triangles;
  double seconds = 0;  ///< the VTK filter's own run (the mask copy excluded)
};

/// Discrete flying edges at the piece's boundary (label 1 of its 0/1 mask), in mm.
McSurface marchingCubes(const PieceMask& piece, const GridFrame& frame);

/// Discrete flying edges on the piece mask with each slice's holes filled (fillHolesPerSlice): the
/// solid the piece's outer contours bound.
McSurface marchingCubesOfOuterContours(const PieceMask& piece, const GridFrame& frame);

/// What MC's surface holds and how far ours is from it.
struct McMeasures {
  std::size_t triangles = 0;
  double volumeMm3 = 0;  ///< enclosed by the MC surface (outward normals, positive)
  /// The mask's voxels times a voxel's volume: a third reference beside ours and MC's. On pieces
  /// a few voxels thin the two surfaces part from it in opposite ways (MC keeps voxels apart
  /// where they touch only at an edge or a corner; our contours and rulings join them).
  double voxelVolumeMm3 = 0;
  /// Ours (A) against MC (B), mm; none when either surface has no triangles (a piece whose
  /// sewing left nothing: there is no distance to a surface that is not there).
  std::optional<DistanceReport> distance;
};

struct McComparison {
  std::size_t triangles = 0;
  std::size_t vertices = 0;
  double seconds = 0;
  double volumeMm3 = 0;  ///< enclosed by the MC surface (outward normals, positive)
  std::optional<DistanceReport> distance;  ///< ours (A) against MC (B), mm; as McMeasures's
  /// The same against MC on the slice-filled mask (marchingCubesOfOuterContours). The method
  /// removes every inner contour (paper §2.1: the mesh has no triangles inside the bone), so the
  /// cavity surfaces MC builds on the raw mask (marrow spaces, holes closed within a slice) have
  /// no counterpart in our mesh by design; they dominate the raw Hausdorff distance and lower the
  /// raw volume. Against the outer solid, what is left is the method's own error.
  McMeasures outer;
};

/// Runs MC on @p piece (raw and slice-filled) and measures our surface against both.
McComparison compareWithMarchingCubes(const PieceMask& piece, const GridFrame& frame,
                                      const SurfaceView& ours, const DistanceOptions& options = {});

}  // namespace fm
