#pragma once
/// @file FileChecks.h
/// Checks of a volume file's own structure, made before ITK reads it and after ITK writes it.
/// ITK's readers accept a truncated or corrupt gzip stream and a short MetaImage data block
/// (they fill the rest with whatever was there, or zeros), abort on a NaN in a NIfTI
/// orientation (vnl), and its writers report no error when the disk fills up.
#include <filesystem>

namespace fm {

/// A NIfTI-1 file, plain or gzip-compressed (.nii, .nii.gz): a finite orientation (sform and
/// qform, when their codes are set), a finite non-zero voxel size, a finite scaling, and at
/// least as many bytes of voxels as the header describes; a gzip stream read to its end with
/// its checksum. NIfTI-2 and unknown headers are left to ITK.
/// @throws InputError naming the file and the problem
void checkNiftiFile(const std::filesystem::path& path);

/// A MetaImage file (.mha, or .mhd with its data file): no NaN or infinite number in its
/// geometry, and the voxels the header describes all present (a compressed block inflated to
/// its end).
/// @throws InputError naming the file and the problem
void checkMetaImageFile(const std::filesystem::path& path);

/// checkNiftiFile or checkMetaImageFile by the file's extension; other formats pass.
void checkVolumeFile(const std::filesystem::path& path);

}  // namespace fm
