#pragma once
/// @file ImageWrite.h
/// Writing volumes and label maps atomically (temp file + rename); the format follows the
/// extension (.nii, .nii.gz, .nrrd, .mha, .mhd is refused: its two files cannot be made atomic).
#include "core/imaging/ImageTypes.h"

#include <filesystem>

namespace fm {

void writeImage(const HuImage& image, const std::filesystem::path& path);
void writeImage(const LabelImage& image, const std::filesystem::path& path);

}  // namespace fm
