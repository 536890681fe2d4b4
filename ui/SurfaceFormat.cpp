#include "ui/SurfaceFormat.h"

#include <QSurfaceFormat>

namespace fm::ui {

void setDefaultSurfaceFormat() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  format.setRedBufferSize(8);
  format.setGreenBufferSize(8);
  format.setBlueBufferSize(8);
  format.setAlphaBufferSize(8);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  // Multisampling in Qt's FBO would make the blit from VTK's framebuffer a resolve of different
  // sample counts, which GL forbids; VTK does its own anti-aliasing when asked.
  format.setSamples(0);
  QSurfaceFormat::setDefaultFormat(format);
}

}  // namespace fm::ui
