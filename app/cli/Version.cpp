#include "Version.h"

#include "GitCommit.h"  // generated at configure time (app/cli/CMakeLists.txt)

#include <OpenMesh/Core/System/config.h>
#include <gdcmVersion.h>
#include <itkVersion.h>
#include <vtkVersion.h>

#if __has_include(<QtCore/qglobal.h>)
#include <QtCore/qglobal.h>
#endif

#include <sstream>

#ifndef FRAGMESH_VERSION
#error "FRAGMESH_VERSION must be defined by the build"
#endif

namespace fm {

std::string_view gitCommit() {
  return FRAGMESH_GIT_COMMIT;
}

std::string versionText(std::string_view program) {
  std::ostringstream out;
  out << program << ' ' << FRAGMESH_VERSION << " (git " << gitCommit() << ")\n";
  // ITK reports the version of the library actually loaded; the others are the versions of the
  // headers compiled against (VTK's runtime "full" version is empty in Debian's build, OpenMesh
  // and GDCM expose only macros without an extra link dependency).
  out << "  ITK " << itk::Version::GetITKVersion() << '\n';
  out << "  VTK " << vtkVersion::GetVTKVersion() << '\n';
  out << "  OpenMesh " << OM_GET_VER << '.' << OM_GET_MAJ << '.' << OM_GET_MIN << '\n';
  out << "  GDCM " << GDCM_VERSION << '\n';
#ifdef QT_VERSION_STR
  out << "  Qt " << qVersion() << " (built against " << QT_VERSION_STR << ")\n";
#endif
  std::string text = out.str();
  text.pop_back();  // CLI11 and QMessageBox add their own line end
  return text;
}

}  // namespace fm
