#pragma once
/// @file DicomFolder.h
/// Synthetic DICOM series for the viewer's tests: a folder can hold several, so the series
/// chooser is tested on real files read through GDCM, with no data at hand.
#include <filesystem>
#include <string>

namespace fm::ui::test {

/// Writes @p slices axial CT slices of @p size × @p size voxels (1 mm, 2 mm apart) into @p folder
/// as one series with UID @p uid: air (-1000 HU) around a bright cube (1200 HU) in the middle of
/// the inner slices. File names start with @p uid, so several series can share a folder.
void writeDicomSeries(const std::filesystem::path& folder, const std::string& uid,
                      const std::string& description, int slices, int size);

}  // namespace fm::ui::test
