#pragma once
/// @file Export.h
/// Writing a fragment mesh for other programs: binary STL, binary PLY, OBJ and VTK XML PolyData.
/// Every export is atomic (core/geometry/AtomicFile.h) and never replaces an input file.
/// The writers are our own rather than OpenMesh::IO's: they must write the whole file to memory
/// first (for the atomic replace), state the patient frame, keep float64 coordinates in PLY and
/// OBJ, and carry the named provenance properties; the tests read every file back with OpenMesh.
#include "core/geometry/AtomicFile.h"
#include "core/mesh/MeshTypes.h"
#include "core/mesh/TriangleSoup.h"

#include <filesystem>
#include <optional>
#include <string>

namespace fm {

enum class MeshFormat {
  Stl,  ///< binary STL, float32 coordinates (the format's only precision), per-face normals
  Ply,  ///< binary little-endian PLY, float64 coordinates, vertex point_id/slice, face cone/step
  Obj,  ///< Wavefront OBJ, coordinates printed with 17 significant digits (exact round trip)
  Vtp,  ///< VTK XML PolyData (ASCII), point data point_id/slice, cell data cone/step
};

/// The patient frame the coordinates are written in.
enum class Frame {
  Lps,  ///< as in the mesh (and ITK, DICOM): x to the patient's left, y posterior
  Ras,  ///< x and y negated: what 3D Slicer uses internally
};

/// @p p (LPS, mm) in @p frame.
Vec3 inFrame(const Vec3& p, Frame frame);

struct ExportOptions {
  /// File format; when unset it follows the extension (.stl, .ply, .obj, .vtp).
  std::optional<MeshFormat> format;
  Frame frame = Frame::Lps;
  /// A line of text stored where the format has room (STL header, PLY/OBJ comment, VTP field).
  std::string description = "FragMesh fragment mesh";
  /// Inputs that must never be overwritten (compared as canonical paths).
  std::vector<std::filesystem::path> protectedPaths;
  /// Test hook: the low-level write (see AtomicWriteOptions::write).
  std::function<ssize_t(int, const void*, std::size_t)> write;
  /// When set, the file is staged in this set (renamed into place by its commit()) instead of
  /// replacing the target at once: a run's meshes land all together or not at all.
  AtomicFileSet* stage = nullptr;
};

/// The frame is stated in every file as "SPACE=LPS" or "SPACE=RAS" (the text 3D Slicer reads
/// from STL headers and OBJ comments); in VTP it is the field-data string array "SPACE".
/// Vertex point ids and slices, and face cones and steps, are written where the format can hold
/// them and the mesh has them (see MeshTypes.h); -1 stands for a missing value.
/// @param mesh  triangles only (other faces are fanned)
/// @throws InputError for an unknown extension with no format given, a protected target, or a
///         mesh with no triangles.
/// @throws IoError when the file cannot be written; the target is then left as it was.
void exportMesh(const TriMesh& mesh, const std::filesystem::path& target,
                const ExportOptions& options = {});

/// Exports a triangle soup over @p cloud as it is, manifold or not: the used points become the
/// vertices (with their point ids and slices). Meant for looking at a mesh that failed
/// validation; a valid mesh goes through toOpenMesh() and the overload above.
/// @throws InputError for an id out of range, an unknown extension, a protected target or a soup
///         with no triangles.
/// @throws IoError when the file cannot be written.
void exportMesh(const PointCloud& cloud, const TriangleSoup& soup,
                const std::filesystem::path& target, const ExportOptions& options = {});

/// The file contents exportMesh() would write, for callers that store them elsewhere.
std::string encodeMesh(const TriMesh& mesh, MeshFormat format, Frame frame,
                       const std::string& description = "FragMesh fragment mesh");

/// The format of @p path's extension (case-insensitive), if it is one of the four.
std::optional<MeshFormat> formatFromExtension(const std::filesystem::path& path);

}  // namespace fm
