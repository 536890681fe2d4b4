#pragma once
/// @file SewFragment.h
/// Hierarchical sewing (paper 2.5): the patches of every leaf cone joined into one closed mesh
/// per fragment piece, in post-order over the tetra-tree, every step recorded.
///
/// Strategy. The paper finds which patch boundaries face each other by projecting them onto the
/// cone's top cover and testing 2D visibility; that projection folds on concave fragments
/// (its section 3: femoral condyles). Here the contours already say it: on every slice pair
/// (k, k + 1), what the patches leave uncovered is a set of holes bounded by contour chains
/// (the seams, where a contour passes from one patch to the next, with any points no patch used)
/// and by the patches' end rungs (SlabHoles.h). Patch triangles that cannot stay are set aside
/// first (they cross one another, reuse a half-edge, or stray: stand wide over bone or empty
/// space, SewingStrategy::strayPatches), so their holes are among these. Each hole is assigned to
/// the lowest tree node holding all the patches around it and filled there, closest first:
/// - two chains (one per slice): the one-to-one rule between them (ChainStrip.h): a Seam step;
/// - more chains (a branching saddle): a bridge edge on one slice between the two branches splits
///   it into two-chain holes: a Branch step;
/// - a whole contour no patch touched, facing a whole contour on the adjacent slice: a Ring;
/// - a whole contour facing nothing (first or last slice, a branch end): a Cap, triangulated in
///   its plane (EarClipping.h), at the root once the hierarchy is sewn;
/// - a hole whose every strip folds because one chain reaches over a ledge the other slice does
///   not cover: the ledge is capped flat, the rest strip-tiled (SewingStrategy::ledges);
/// - once the soup is clean, a seam or branch whose fan stands over empty space or bone (a lobe
///   of one slice past the other's contour, or a bay the other slice covers) is re-filled with the
///   lobe or bay capped flat, when that re-fill crosses nothing (SewingCounts::polishedFans).
/// Gaps wider than SewingOptions::maxGapMm move up to the root. Whatever stays open (a refused
/// fill) is closed by the Fallback over its own vertices and counted. Every triangle passes the
/// manifold guard (HalfEdgeGuard.h): a fill that would break the mesh is refused, not forced.
#include "core/geometry/PointCloud.h"
#include "core/patches/Patch.h"
#include "core/sewing/SewingOptions.h"
#include "core/sewing/SewingResult.h"
#include "core/tetratree/TetraTree.h"

#include <atomic>
#include <memory>
#include <vector>

namespace fm {

/// The patches built from the clusters of one leaf cone.
struct LeafPatches {
  NodeId leaf = kNoNode;
  std::vector<Patch> patches;
};

/// How much of the slices' geometry the sewing's local choices consult, beyond the paper's
/// rules. sewFragment tries them in index order and keeps the first valid soup (or the least
/// defective): each choice fixes cases the others get wrong, and none is right everywhere.
struct SewingStrategy {
  /// Saddle bridges in the cleft between branches first (a chord crossing no contour, in one
  /// slice's region only), and a whole contour is joined only to what its region overlaps on
  /// the other slice (else capped).
  bool regionTests = true;
  /// Overhangs: a hole whose strips all fold has its ledge (a part of one chain over a region the
  /// other slice does not cover) capped flat over its own points, the rest tiled as usual.
  bool ledges = true;
  /// Stray patch triangles: a patch triangle standing wide over bone or empty space (a strip's
  /// end fan across a thin bar, or over a notch) is set aside before sewing, with its strip
  /// neighbours, and the seams re-tile the hole.
  bool strayPatches = true;
  /// The fallback closes a loop the hierarchy left open over two neighbouring slices with the
  /// seam rules (a strict fill, its step a seam the stray-fan polish may re-fill) before the
  /// least-area triangulation, which crosses what it meets.
  bool seamFallback = false;
};
inline constexpr int kSewingStrategyCount = 4;
/// 0: region tests, ledges and stray patch triangles set aside; 1: region tests and ledges;
/// 2: region tests only; 3: the closest-bridge rules alone. sewFragment runs each without the
/// seam fallback, then, when that is not valid and its fallback met a loop the seam fallback
/// tries, with it. Not always with it: the long-bone phantom's shaft is valid with the plain
/// fallback and keeps 10 crossing pairs or pinched vertices with it; on a piece no plain
/// strategy closes, it lets the repair converge (abdomen-ct label 1, strategy 1).
constexpr SewingStrategy sewingStrategy(int index) {
  return index == 0   ? SewingStrategy{true, true, true}
         : index == 1 ? SewingStrategy{true, true, false}
         : index == 2 ? SewingStrategy{true, false, false}
                      : SewingStrategy{false, false, false};
}

struct PreparedPatches;  // SewFragment.cpp

/// The patches of one piece as the sewing takes them in: checked, the triangles that cross,
/// double a half-edge or (SewingStrategy::strayPatches) stray set aside, and the holes they leave
/// on every slice pair traced. That depends on the cloud and the patches (and on strayPatches),
/// not on the sewing options, and it is a quarter of a re-sew on a pelvis fragment: kept here
/// between sewings, a change of a sewing option (the viewer's slider, the bench's re-sew) sews
/// without redoing it. Whoever changes the cloud, the tree or the patches calls clear(); a
/// preparation of another number of points or of other patches (by a hash of their leaves and
/// triangles) is not taken either way. The runs of one sewing (a strategy sewn ahead) share it
/// from two threads. A moved-from one may only be assigned to or destroyed.
class SewingPreparation {
 public:
  SewingPreparation();
  ~SewingPreparation();
  SewingPreparation(SewingPreparation&&) noexcept;
  SewingPreparation& operator=(SewingPreparation&&) noexcept;

  /// Forgets what it holds (the cloud, the tree or the patches changed).
  void clear();
  /// How many preparations it holds: one per value of SewingStrategy::strayPatches sewn.
  std::size_t size() const;
  /// How many it has made since it was constructed (clear() does not reset it), for the tests.
  std::size_t made() const;

  struct Impl;  ///< SewFragment.cpp
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// Sews the patches of one fragment piece.
/// @param[in] cloud           the piece's points (the patches' ids index it)
/// @param[in] tree            the tetra-tree the patches were built in (built from @p cloud)
/// @param[in] patchesPerLeaf  patches of each leaf, triangles outward in mm (as buildPatch
///                            returns them); leaves may be missing or repeated
/// @param[in] options         validated (InputError otherwise)
/// @return the soup (outward in mm, vertices = contour points only), the step log, the counts
/// Not to be called from a TBB task whose group may be cancelled: a cancelled group cancels the
/// loops nested in its task, which return with their work half done (the sewing's own runs sewn
/// ahead are stopped by a flag instead).
/// @param[in] cancel          when set and true, the sewing stops at its next fill (Cancelled):
///                            a piece's sewing can take a minute, the viewer's next change should
///                            not wait for it
/// @throws InputError for invalid options, a leaf id that is not a leaf of @p tree, or a patch
///         id outside @p cloud
/// @param[in] runAhead        on a piece whose first run is not valid, sew the next strategy's
///                            first run meanwhile, a task for a TBB worker in an arena of its
///                            own; the result is the same either way (false: one run at a
///                            time, for the tests that say so)
/// @param[in] known           the crossing memo of an earlier soup over @p cloud (the last one
///                            sewn or validated), or none: the repair's search of the whole soup
///                            takes the pairs it holds from it (same answer, less work); the
///                            result's crossingMemo is the memo of the soup it searched
/// @param[in,out] prepared    the preparation of these patches kept from an earlier sewing, or
///                            none: what it lacks is made and kept in it (same result either way)
/// @throws Cancelled when @p cancel became true
SewingResult sewFragment(const PointCloud& cloud, const TetraTree& tree,
                         const std::vector<LeafPatches>& patchesPerLeaf,
                         const SewingOptions& options = {},
                         const std::atomic<bool>* cancel = nullptr, bool runAhead = true,
                         const CrossingMemo* known = nullptr,
                         SewingPreparation* prepared = nullptr);

}  // namespace fm
