#pragma once
/// @file Workspace.h
/// A saved viewer session as JSON: the input, every option by its Parameters key (so the file
/// survives options being added or reordered), the camera and the view's layers.
#include "core/pipeline/PipelineOptions.h"

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace fm::ui {

struct CameraState {
  std::array<double, 3> position{0, -1, 0}, focalPoint{0, 0, 0}, viewUp{0, 0, 1};
  double viewAngle = 30;
};

struct Workspace {
  std::string input;   ///< path or "phantom:KIND"
  std::string labels;  ///< label map path, may be empty
  std::string series;  ///< DICOM series UID, empty for the folder's largest (or not DICOM)
  PipelineOptions options;
  std::optional<CameraState> camera;
  std::map<std::string, bool> layers;  ///< layer name → shown
  int coneLevel = 1;
};

/// The format version this FragMesh writes and the newest it reads. 2: the option
/// "sewing.work_per_point" (an older FragMesh refuses it as a newer file, not an unknown option).
inline constexpr int kWorkspaceVersion = 2;

/// The JSON text of @p workspace (what saveWorkspace writes).
std::string workspaceJson(const Workspace& workspace);
/// Writes @p workspace atomically. @throws IoError
void saveWorkspace(const Workspace& workspace, const std::filesystem::path& path);
/// Reads a workspace; unknown option keys are reported, not ignored. A file that is not a JSON
/// object (corrupt, truncated) or whose "version" is newer than kWorkspaceVersion is refused
/// with a message saying so; a file with no "version" is read as version 1.
/// @throws InputError, IoError
Workspace loadWorkspace(const std::filesystem::path& path);

}  // namespace fm::ui
