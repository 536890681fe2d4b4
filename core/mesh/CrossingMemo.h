#pragma once
/// @file CrossingMemo.h
/// One soup's crossing pairs, kept for the next crossing search on a soup that shares most of
/// its triangles. A change of a tuning option in the viewer re-sews or re-patches a piece and
/// keeps nearly all of them (002 label 21: all 196 160 after a sewing-threshold change, 99.2 %
/// after a leaf-size change), and the search over all pairs is the costliest check of both the
/// sewing's repair and the validation.
#include "core/mesh/TriangleSoup.h"

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace fm {

/// The crossing pairs selfIntersectingPairs() found on one soup, by the triangles' corner sets.
/// Whether two triangles intersect depends on their corner ids (which corners they share) and
/// those corners' positions alone, not on the corners' order or on where the triangles sit in a
/// soup; so over positions equal to the memo's, the pairs of two triangles it holds are known,
/// and a search of another soup tests only the pairs with a triangle it does not hold. Its
/// answer is the full search's, exactly (tests/mesh/CrossingMemoTest.cpp compares the two on
/// soups changed every way). That holds where the exact predicates are exact, for finite
/// coordinates whose products neither overflow nor underflow (beyond about 1e±100; CT
/// millimetres are far inside): outside it the full search itself depends on the order of a
/// pair's corners. A memo is never made over a coordinate that is not finite.
class CrossingMemo {
 public:
  using Pairs = std::vector<std::pair<std::size_t, std::size_t>>;

  /// selfIntersectingPairs(@p positions, @p triangles), the pairs of two triangles the memo
  /// holds taken from it. A full search when the memo is empty, was made over other positions,
  /// or an index does not fit the memo's keys (2^21 points and more). Safe to call from several
  /// threads at once. @p held, when given, is set to how many triangles the memo held (0: a
  /// full search).
  Pairs pairs(std::span<const Vec3> positions, std::span<const Triangle> triangles,
              std::size_t* held = nullptr) const;

  /// The memo of @p triangles over @p positions, whose crossing pairs are @p found (as
  /// selfIntersectingPairs() gives them, indices into @p triangles). Empty when an index does not
  /// fit its keys or a coordinate is not finite.
  static CrossingMemo of(std::span<const Vec3> positions, std::span<const Triangle> triangles,
                         const Pairs& found);

  /// pairs(), then this becomes the memo of @p triangles.
  Pairs update(std::span<const Vec3> positions, std::span<const Triangle> triangles);

  bool empty() const { return !held_; }
  /// How many triangles of the last update() the memo held before it (0: a full search).
  std::size_t lastHeld() const { return lastHeld_; }

 private:
  bool held_ = false;
  std::vector<Vec3> positions_;
  std::vector<std::uint64_t> keys_;  ///< the corner sets held, sorted, each once
  /// The crossing pairs as corner sets (lesser key, greater key), sorted, each once.
  std::vector<std::pair<std::uint64_t, std::uint64_t>> crossing_;
  std::size_t lastHeld_ = 0;
};

}  // namespace fm
