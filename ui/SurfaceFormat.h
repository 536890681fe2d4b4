#pragma once
/// @file SurfaceFormat.h
/// The OpenGL context every FragMesh view needs, set once for the whole application.
namespace fm::ui {

/// Makes OpenGL 3.2 core (24-bit depth, 8-bit stencil, no multisampling) Qt's default surface
/// format. Must run before the QApplication is constructed: VTK's OpenGL2 backend needs a 3.2 core
/// context, and Qt creates the shared context of every QOpenGLWidget from the default format.
void setDefaultSurfaceFormat();

}  // namespace fm::ui
