#pragma once
/// @file SewingResult.h
/// What the sewing stage returns: the fragment's triangle soup and the step log that built it.
/// The log replays: applying the steps in order (each appends soup.triangles[begin, end))
/// reproduces the soup, undoing them in reverse empties it. The viewer animates it; reports
/// count it.
#include "core/mesh/CrossingMemo.h"
#include "core/mesh/TriangleSoup.h"
#include "core/tetratree/TetraTree.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace fm {

enum class SewKind : std::uint8_t {
  Patch,     ///< a leaf cluster's patch (paper 2.4), copied in
  Seam,      ///< a gap strip between two patch boundaries on one slice pair, found by seams
  Ring,      ///< a whole contour sewn to a whole contour of the adjacent slice (no patch there)
  Branch,    ///< a branching saddle on one slice pair, split by a bridge edge into two strips
  Cap,       ///< a contour polygon triangulated in its slice plane (stack end or branch end)
  Fallback,  ///< a boundary loop left after the hierarchy, closed over its own vertices
};
inline constexpr std::size_t kSewKindCount = 6;

/// A readable name of @p kind ("seam"), for reports and the viewer.
const char* toString(SewKind kind);

/// One recorded step.
struct SewStep {
  SewKind kind = SewKind::Seam;
  int level = 0;                       ///< tetra-tree level of `node` (0 the root)
  NodeId node = kRootNode;             ///< the node at which the step ran (post-order)
  std::array<int, 2> patches{-1, -1};  ///< patches joined (index in SewingResult::patchLeaf),
                                       ///< -1 where none (caps, fallback)
  int slice = -1;         ///< lower slice k of the slice pair (k, k + 1), or the cap's slice
  std::size_t begin = 0;  ///< triangles added: soup.triangles[begin, end)
  std::size_t end = 0;
  /// Boundary polylines used, contour (counter-clockwise) order: for a seam the chain on slice k
  /// then the chain on slice k + 1; for a cap or a fallback loop the loop itself.
  std::vector<std::vector<PointId>> polylines;
  double widthMm = 0.0;  ///< the gap width the sewing threshold was compared with (seams)
};

/// Exact counts of one run.
struct SewingCounts {
  std::array<std::size_t, kSewKindCount> trianglesByKind{};  ///< indexed by SewKind
  std::array<std::size_t, kSewKindCount> stepsByKind{};
  std::size_t fallbackLoops = 0;     ///< boundary loops closed by the fallback (drive it down)
  std::size_t openLoops = 0;         ///< loops left open (too large, or no manifold closing)
  std::size_t openLoopVertices = 0;  ///< vertices on them
  std::size_t deferredGaps = 0;      ///< gaps wider than maxGapMm passed up at least one level
  std::size_t crossingFills = 0;     ///< gap strips closed although no tiling tried avoids
                                     ///< crossing a triangle of their slice pair
  std::size_t rejectedFills = 0;     ///< fills refused because a triangle would break manifoldness
  std::size_t rejectedPatchTriangles = 0;  ///< patch triangles reusing a half-edge of an earlier
                                           ///< one (a patch-stage defect; their hole is left to
                                           ///< the fallback)
  std::size_t prunedPatchTriangles = 0;    ///< patch triangles set aside before sewing because
                                           ///< they cross another patch triangle of their slice
                                           ///< pair, share a half-edge with one, or (strategy 0)
                                           ///< stray over bone or empty space (with their strip
                                           ///< neighbours); the seams re-tile their holes
  std::size_t repairRounds = 0;            ///< rounds of the final repair that found defects
  std::size_t repairedTriangles = 0;       ///< triangles the repair took out (crossing or around a
                                           ///< pinched vertex, with their neighbours) and re-tiled
  std::size_t unrepaired = 0;              ///< crossing pairs + pinched vertices left after repair
  std::size_t flatPiecesDropped = 0;       ///< flat pieces open along their border and joined
                                           ///< to the rest by vertices only, taken out at the end
  ///< (caps over contours nothing closed on the other side)
  std::size_t flatContours = 0;  ///< contours with no partner on either side (left out: a
                                 ///< single-slice sliver bounds no volume)
  std::size_t polishedFans = 0;  ///< seams and branches re-filled with a lobe or bay capped
                                 ///< because their fan stood over empty space or bone
  /// The piece's sewing reached SewingOptions::workPerPoint: a search was cut short, so the
  /// soup may be more defective (crossings, fallback loops) than a longer search would leave.
  bool workLimitReached = false;
  std::size_t crossingTests = 0;  ///< exact crossing tests the piece's sewing made, all runs
  int strategy = 0;               ///< the SewingStrategy kept (sewingStrategy index)
  bool seamFallback = false;      ///< ... with SewingStrategy::seamFallback
  int strategiesRun = 0;  ///< sewing runs sewFragment made, a strategy's seam-fallback run apart
                          ///< (it stops at the first valid)

  std::size_t triangles(SewKind k) const { return trianglesByKind[static_cast<std::size_t>(k)]; }
  std::size_t steps(SewKind k) const { return stepsByKind[static_cast<std::size_t>(k)]; }
};

struct SewingResult {
  /// Triangles over the PointCloud's ids, outward in mm; cone = the tetra-tree node of the step
  /// that made the triangle (the leaf for patch triangles), step = index into `steps`.
  TriangleSoup soup;
  std::vector<SewStep> steps;
  SewingCounts counts;
  std::vector<NodeId> patchLeaf;  ///< the leaf each patch came from, by patch index
  /// The crossing pairs of the soup the repair first searched whole (the sewn soup before the
  /// repair and the polish changed a few of its triangles), for the validation's search of the
  /// final soup; empty when the repair did not search (or CrossingMemo::of() made none).
  CrossingMemo crossingMemo;
};

}  // namespace fm
