#pragma once
/// @file StudySource.h
/// What the CLI and the viewer accept as INPUT: a DICOM folder, a volume file, or "phantom:KIND" (a
/// synthetic phantom generated in memory, so every command runs with no data at hand).
#include "core/imaging/ImageIO.h"

#include <string>

namespace fm {

struct StudySource {
  Study study;
  LabelImage::Pointer truth;  ///< phantoms only: their true fragment labels
};

/// Loads INPUT. "phantom:KIND" builds that phantom at its default size.
StudySource openStudy(const std::string& input, const LoadOptions& options);

}  // namespace fm
