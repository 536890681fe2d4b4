#pragma once
/// @file DicomSeriesReader.h
/// Reads one DICOM series of a folder into a HU volume, checking how its slices are laid out.
#include "core/imaging/ImageIO.h"

namespace fm {

/// Loads the series chosen by @p options (default the largest) of @p folder.
/// Slices are ordered by position along the slice normal; uneven spacing is resampled to an even
/// grid (linear in the slice direction, Study::resampled says so); a gantry tilt is refused.
Study readDicomStudy(const std::filesystem::path& folder, const LoadOptions& options);

/// How the slices of a series are laid out, from their ImagePositionPatient values (mm) projected
/// on the slice normal. Exposed for tests.
struct SliceLayout {
  double medianGapMm = 0;
  double maxDeviationMm = 0;  ///< largest |gap - median|
  double tiltDegrees = 0;     ///< angle between the slice stack's axis and the slice normal
  bool uneven = false;        ///< gaps differ by more than max(0.01 mm, 1 % of the median)
};
SliceLayout analyseSliceLayout(const std::vector<Vec3>& positions, const Vec3& normal);

}  // namespace fm
