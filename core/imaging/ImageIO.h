#pragma once
/// @file ImageIO.h
/// Loading CT studies: a DICOM folder (through GDCM, compressed transfer syntaxes included) or a
/// volume file (NIfTI .nii/.nii.gz, NRRD .nrrd/.nhdr, MetaImage .mha/.mhd), and label maps.
#include "core/imaging/ImageTypes.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace fm {

/// One DICOM series found in a folder.
struct DicomSeries {
  std::string uid;
  std::string description;         ///< SeriesDescription (0008,103E), may be empty
  std::string modality;            ///< (0008,0060)
  std::vector<std::string> files;  ///< ordered by slice position along the slice normal
};

/// Lists the DICOM series of @p folder (non-recursive), largest first.
/// @throws InputError when the folder does not exist or holds no DICOM image.
std::vector<DicomSeries> listDicomSeries(const std::filesystem::path& folder);

struct LoadOptions {
  std::optional<std::string> seriesUid;  ///< DICOM: the series to load; default the largest
  /// Refuse studies whose voxel buffer would exceed this many bytes (0 = the machine's available
  /// memory decides). Checked from the header, before any allocation.
  std::uint64_t maxBytes = 0;
};

/// A loaded CT study.
struct Study {
  HuImage::Pointer ct;           ///< HU, LPS mm
  std::filesystem::path source;  ///< the file or folder it came from
  std::string seriesUid;         ///< DICOM only
  std::string seriesDescription;
  std::vector<DicomSeries> allSeries;  ///< DICOM only: every series of the folder
  bool resampled = false;              ///< uneven DICOM slice spacing was resampled to an even grid
  std::string note;                    ///< anything the user should know about how it was read
};

/// Loads a CT study from a DICOM folder or a volume file, in HU.
/// @throws InputError / IoError with a message that names the problem and what to do.
Study loadStudy(const std::filesystem::path& path, const LoadOptions& options = {});

/// Loads a label map (integer or float labels, rounded to the nearest integer) and checks that it
/// lies on the same grid as @p reference (when given).
/// @throws InputError when the grids differ or labels are out of 0..65535.
LabelImage::Pointer loadLabelMap(const std::filesystem::path& path, const HuImage* reference);

/// Min and max of an image's voxels.
std::pair<float, float> valueRange(const HuImage& image);

/// Every file the input @p path stands for, so that no output replaces one: the path itself,
/// the data file a .mhd or .nhdr header names, and with @p study (loaded from @p path) every
/// file of every DICOM series of its folder; then the same of @p alongside (a label map), if any.
std::vector<std::filesystem::path> inputFiles(const std::filesystem::path& path,
                                              const Study* study = nullptr,
                                              const std::filesystem::path& alongside = {});

/// The lower-case extension of @p path's file name, ".nii.gz" taken as one (".nii.gz", ".mha").
std::string lowerExtension(const std::filesystem::path& path);

/// Registers ITK's GDCM, NIfTI, NRRD and MetaImage readers and writers (idempotent).
void registerImageIo();

}  // namespace fm
