#pragma once
/// @file MeshExport.h
/// Exporting the viewer's fragment meshes through core/mesh/Export.h, one file per piece.
#include "core/mesh/Export.h"
#include "core/pipeline/Pipeline.h"

#include <filesystem>
#include <vector>

namespace fm::ui {

/// Writes pieces @p which of @p pipeline into @p folder as label<L>_piece<P>.<ext>. A piece whose
/// soup is not a valid halfedge mesh is written as a raw soup (for inspection), never skipped.
/// The files land together or not at all (AtomicFileSet): a full disk at the third piece leaves
/// the folder as it was.
/// @returns the files written. @throws InputError, IoError (from Export.h)
std::vector<std::filesystem::path> exportPieces(const Pipeline& pipeline,
                                                const std::vector<std::size_t>& which,
                                                const std::filesystem::path& folder,
                                                MeshFormat format, Frame frame);

}  // namespace fm::ui
