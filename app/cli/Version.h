#pragma once
/// @file Version.h
/// What `--version` prints: FragMesh's version, the git commit it was built from, and the
/// versions of the libraries compiled in, so a bug report names the exact build.
#include <string>
#include <string_view>

namespace fm {

/// The short git commit FragMesh was configured from, or "unknown" (a source tarball, no git).
std::string_view gitCommit();

/// Multi-line text: "<program> <version> (git <commit>)" then one "  <library> <version>" line
/// per library this translation unit sees: ITK, VTK, OpenMesh, GDCM, and Qt when the target
/// that compiles Version.cpp has Qt's headers (the viewer).
std::string versionText(std::string_view program);

}  // namespace fm
