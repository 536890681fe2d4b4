#pragma once
/// @file RegionMerge.h
/// Merging an over-segmentation back into fragments on its region adjacency graph.
#include "core/imaging/ImageTypes.h"

#include <cstddef>

namespace fm {

/// The contact ratio of two neighbouring regions: the area of their shared boundary (mm², voxel
/// faces) over the area scale of the smaller one, (its volume in mm³)^(2/3). Dimensionless: two
/// equal cubes sharing a whole face have 1, a cube cut in half by a plane 1.59; a fracture
/// fragment resting on its neighbour through a few bridges of bone, or a joint, has a few tenths
/// or less.
double contactRatio(double sharedAreaMm2, double smallerVolumeMm3);

/// Merges neighbouring regions of @p regions, most touching pair first, while their contact
/// ratio is at least @p minContact; the contact of a merged pair is the sum of its parts'
/// contacts. Deterministic (ties are broken by label). Relabels in place to 1..n in the order of
/// each fragment's smallest old label; 0 stays background.
/// @param regions  label map (0 = background), 6-connected faces count as contact
/// @param minContact  the smallest contact ratio at which two regions are one fragment (>= 0)
/// @return n, the number of fragments left
std::size_t mergeByContact(LabelImage& regions, double minContact);

}  // namespace fm
