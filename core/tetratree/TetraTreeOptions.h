#pragma once
/// @file TetraTreeOptions.h
/// The user-facing parameters of the tetra-tree stage.
#include <cstddef>

namespace fm {

struct TetraTreeOptions {
  /// Orient the octahedron of root cones on the fragment's principal axes (classification then
  /// does not change when the scan is rotated); false: on the scanner's i, j, k axes.
  bool principalAxes = true;
  /// Deepest level a leaf may reach. Level 0 is the root (all space around the apex), level 1 the
  /// 8 root cones; a root cone is split at most maxDepth - 1 times. Range 1..13 (13: the cone
  /// vertices stay exact integers, see TetraCone). 7 allows 32768 leaves, far more than a
  /// fragment needs, so in practice maxLeafPoints decides.
  int maxDepth = 7;
  /// A cone holding more points than this is split (adaptive subdivision: dense regions such as
  /// the ends of a long bone get small cones). 1500 contour points is about 1500 mm of contour at
  /// 1 mm spacing, e.g. 15-30 slices of a 50-100 mm arc: enough slices for the patch stage's
  /// strips to be worth building, few enough that one cone rarely holds more than the one-to-one,
  /// one-to-two and two-to-two cases.
  std::size_t maxLeafPoints = 1500;

  bool operator==(const TetraTreeOptions&) const = default;
};

/// Throws InputError when an option is out of range.
void validate(const TetraTreeOptions& options);

}  // namespace fm
