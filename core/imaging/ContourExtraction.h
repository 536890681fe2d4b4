#pragma once
/// @file ContourExtraction.h
/// Per fragment piece and per slice, the outer marching-squares contours of its mask (paper §2.2).
#include "core/geometry/Contours.h"
#include "core/imaging/ImageTypes.h"

#include <array>
#include <span>
#include <vector>

namespace fm {

struct ContourOptions {
  /// Contour simplification tolerance (mm): points closer than this to the simplified polyline
  /// are dropped (Douglas–Peucker); the kept points are original contour points. 0 keeps all.
  double simplifyToleranceMm = 0.0;
  /// Pieces (connected components of one label) smaller than this many voxels are skipped:
  /// a few voxels of a label map's noise carry no surface worth meshing.
  std::int64_t minPieceVoxels = 8;
  /// How deep a one-slice slot must be to be filled where a piece's mesh crosses itself (see
  /// contoursOfPiece's slot seeds); 0 fills none. A slot voxel is empty on its slice (holes
  /// filled) and bone on both neighbouring slices at every pixel within depth - 1 of it
  /// (Chebyshev). A slot one slice thin has its floor and its ceiling in the same slice plane: a
  /// surface whose vertices are the contour points cannot hold them apart where no contour of the
  /// neighbouring slices is near, and its triangles there cross. Near those contours the walls
  /// slope, and that rim of the slot stays.
  int slotFillDepth = 2;
  /// Only these labels (empty = every label of the map).
  std::vector<int> labels;

  bool operator==(const ContourOptions&) const = default;
};

/// One connected piece of one label (8-connected within each slice, face-connected between
/// slices: the voxels the meshing engine can join into one surface), as a 0/1 mask cropped to its
/// bounding box and padded by one empty voxel in i and j (so every marching-squares contour
/// closes). Pieces of a label are numbered by size, largest first.
struct PieceMask {
  int label = 0;
  int piece = 0;
  std::int64_t voxels = 0;
  MaskImage::Pointer mask;       ///< index (0, 0, 0) is the label map's voxel `offset`
  std::array<long, 3> offset{};  ///< label-map index of the mask's voxel (0, 0, 0)
};

/// The pieces of every label (or of options.labels), ordered by label, then piece; pieces smaller
/// than options.minPieceVoxels are skipped.
std::vector<PieceMask> labelPieces(const LabelImage& labels, const ContourOptions& options);

/// A voxel of a piece's mask: its (i, j, k) index in PieceMask::mask.
using VoxelIndex = std::array<long, 3>;

/// The outer contours of one piece (see extractContours) in the label map's frame @p frame.
/// Slices are contoured in parallel on @p threads threads (0 = every core, 1 = the calling
/// thread only); the result does not depend on the thread count.
/// The one-slice slots (ContourOptions::slotFillDepth) at @p slotSeeds are filled first: each
/// is the 8-connected set of slot voxels of one slice within a voxel of a seed. The mask given
/// is not changed; FragmentContours::slotVoxelsFilled counts them.
FragmentContours contoursOfPiece(const PieceMask& piece, const GridFrame& frame,
                                 const ContourOptions& options, int threads = 0,
                                 std::span<const VoxelIndex> slotSeeds = {});

/// Extracts, for each label and each of its connected pieces (labelPieces), the outer contours
/// of every slice (k = constant) through the ITK marching-squares filter at level 0.5. Contours
/// are closed, counter-clockwise in (i, j), and nested ones are removed by the Feito–Torres
/// inclusion test (kept in FragmentContours::inner for display). Ordered by label, then piece.
/// Each piece's slices run on @p threads threads (0 = every core), as in contoursOfPiece.
std::vector<FragmentContours> extractContours(const LabelImage& labels,
                                              const ContourOptions& options, int threads = 0);

/// Keeps the contours of one slice that lie inside no other contour of it; the others are
/// returned in @p inner. Contours must not cross (true of marching squares).
std::vector<Contour> keepOuterContours(std::vector<Contour> slice, std::vector<Contour>* inner);

}  // namespace fm
