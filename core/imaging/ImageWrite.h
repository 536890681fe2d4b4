#pragma once
/// @file ImageWrite.h
/// Writing volumes and label maps atomically (temp file + rename); the format follows the
/// extension (.nii, .nii.gz, .nrrd, .mha, .mhd is refused: its two files cannot be made atomic).
#include "core/imaging/ImageTypes.h"

#include <filesystem>

namespace fm {

/// Refuses, before any work, a volume target writeImage would refuse: an extension that is not
/// .nii, .nii.gz, .nrrd or .mha (.mhd included), a folder that does not exist, or a folder.
/// @throws InputError, IoError naming the problem
void checkImageTarget(const std::filesystem::path& path);

void writeImage(const HuImage& image, const std::filesystem::path& path);
void writeImage(const LabelImage& image, const std::filesystem::path& path);

}  // namespace fm
