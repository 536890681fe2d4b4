#include "ui/MeshExport.h"

#include "core/geometry/Error.h"
#include "core/mesh/MeshConversion.h"

namespace fm::ui {

std::vector<std::filesystem::path> exportPieces(const Pipeline& pipeline,
                                                const std::vector<std::size_t>& which,
                                                const std::filesystem::path& folder,
                                                MeshFormat format, Frame frame) {
  static constexpr const char* kExtension[] = {".stl", ".ply", ".obj", ".vtp"};
  std::filesystem::create_directories(folder);
  ExportOptions options;
  options.format = format;
  options.frame = frame;
  options.protectedPaths.push_back(pipeline.study().source);
  AtomicFileSet files;  // all of the pieces or none: renamed into place together
  options.stage = &files;
  std::vector<std::filesystem::path> written;
  for (std::size_t i : which) {
    const FragmentMesher& m = *pipeline.pieces().at(i);
    const auto target =
        folder / ("label" + std::to_string(m.contours().label) + "_piece" +
                  std::to_string(m.contours().piece) + kExtension[static_cast<int>(format)]);
    try {
      exportMesh(toOpenMesh(m.cloud(), m.sewing().soup), target, options);
    } catch (const InputError&) {
      // Not a halfedge mesh: the raw soup still shows the user what went wrong.
      exportMesh(m.cloud(), m.sewing().soup, target, options);
    }
    written.push_back(target);
  }
  files.commit();
  return written;
}

}  // namespace fm::ui
