#include "ui/VtkWidget.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QOpenGLFunctions>
#include <QWheelEvent>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>

namespace fm::ui {
namespace {

constexpr unsigned long kWindowEvents[] = {
    vtkCommand::WindowMakeCurrentEvent, vtkCommand::WindowIsCurrentEvent,
    vtkCommand::WindowFrameEvent, vtkCommand::WindowIsDirectEvent,
    vtkCommand::WindowSupportsOpenGLEvent};

/// The VTK name of a Qt key, for the interaction styles' key bindings ("r" resets the camera).
const char* keySymOf(int key) {
  switch (key) {
    case Qt::Key_Left:
      return "Left";
    case Qt::Key_Right:
      return "Right";
    case Qt::Key_Up:
      return "Up";
    case Qt::Key_Down:
      return "Down";
    case Qt::Key_Escape:
      return "Escape";
    case Qt::Key_Return:
      return "Return";
    case Qt::Key_Space:
      return "space";
    case Qt::Key_Shift:
      return "Shift_L";
    case Qt::Key_Control:
      return "Control_L";
    default:
      return nullptr;
  }
}

}  // namespace

VtkWidget::VtkWidget(QWidget* parent) : QOpenGLWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  // Qt owns the context and the default framebuffer; VTK renders into its own framebuffer in
  // Qt's context and leaves the copy to paintGL().
  window_->SetOwnContext(false);
  window_->SetFrameBlitModeToNoBlit();
  window_->SetReadyForRendering(false);
  window_->SetForceMaximumHardwareLineWidth(1);
  window_->AddRenderer(renderer_);
  window_->SetInteractor(interactor_);
  interactor_->SetRenderWindow(window_);
  // The interactor must not render on its own: a render outside paintGL() runs with no current
  // context. It asks for a repaint instead, and paintGL() renders.
  interactor_->EnableRenderOff();
  style_ = vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
  interactor_->SetInteractorStyle(style_);

  vtkNew<vtkCallbackCommand> windowCallback;
  windowCallback->SetClientData(this);
  windowCallback->SetCallback([](vtkObject* caller, unsigned long id, void* self, void* callData) {
    static_cast<VtkWidget*>(self)->onWindowEvent(caller, id, callData);
  });
  for (unsigned long id : kWindowEvents) window_->AddObserver(id, windowCallback);

  vtkNew<vtkCallbackCommand> renderCallback;
  renderCallback->SetClientData(this);
  renderCallback->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    static_cast<VtkWidget*>(self)->update();
  });
  interactor_->AddObserver(vtkCommand::RenderEvent, renderCallback);
}

VtkWidget::~VtkWidget() {
  // VTK frees its GL resources in the context they were made in.
  if (initialized_) {
    makeCurrent();
    window_->Finalize();
    doneCurrent();
  }
}

vtkRenderer* VtkWidget::renderer() const {
  return renderer_;
}
vtkGenericOpenGLRenderWindow* VtkWidget::renderWindow() const {
  return window_;
}
vtkGenericRenderWindowInteractor* VtkWidget::interactor() const {
  return interactor_;
}

void VtkWidget::setInteractorStyle(vtkInteractorStyle* style) {
  style_ = style;
  interactor_->SetInteractorStyle(style);
}

void VtkWidget::onWindowEvent(vtkObject*, unsigned long eventId, void* callData) {
  switch (eventId) {
    case vtkCommand::WindowMakeCurrentEvent:
      // Not QOpenGLWidget::makeCurrent(): that also binds Qt's FBO behind the back of VTK's state
      // cache, and VTK then draws into the wrong framebuffer (the view stays blank).
      if (context()) context()->makeCurrent(context()->surface());
      break;
    case vtkCommand::WindowIsCurrentEvent:
      *static_cast<bool*>(callData) = context() && QOpenGLContext::currentContext() == context();
      break;
    case vtkCommand::WindowIsDirectEvent:
    case vtkCommand::WindowSupportsOpenGLEvent:
      *static_cast<int*>(callData) = 1;
      break;
    case vtkCommand::WindowFrameEvent:
      // VTK finished a frame it rendered outside paintGL() (e.g. picking): show it.
      if (!window_->GetReadyForRendering()) break;
      update();
      break;
    default:
      break;
  }
}

int VtkWidget::scaled(double logical) const {
  return static_cast<int>(logical * devicePixelRatioF() + 0.5);
}

void VtkWidget::initializeGL() {
  window_->SetReadyForRendering(true);
  window_->InitializeFromCurrentContext();
  window_->SetSize(scaled(width()), scaled(height()));
  interactor_->SetSize(scaled(width()), scaled(height()));
  interactor_->Initialize();
  initialized_ = true;
}

void VtkWidget::resizeGL(int w, int h) {
  window_->SetSize(scaled(w), scaled(h));
  interactor_->SetSize(scaled(w), scaled(h));
  interactor_->ConfigureEvent();
}

void VtkWidget::paintGL() {
  if (!initialized_) return;
  vtkOpenGLState* state = window_->GetState();
  // Qt changed GL state since the last frame (its own FBO, viewport, blending): VTK's cache of it
  // is stale, so read it again and restore it after VTK is done.
  state->Reset();
  state->Push();
  window_->Render();

  const int w = scaled(width()), h = scaled(height());
  state->PushDrawFramebufferBinding();
  QOpenGLExtraFunctions* f = context()->extraFunctions();
  f->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  const GLenum attachment = GL_COLOR_ATTACHMENT0;
  f->glDrawBuffers(1, &attachment);
  window_->BlitDisplayFramebuffer(0, 0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);

  // Opaque: Mesa and some compositors blend a widget's alpha with what lies behind it, and VTK
  // leaves alpha at the background's (often 0).
  GLboolean mask[4];
  GLfloat clear[4];
  f->glGetBooleanv(GL_COLOR_WRITEMASK, mask);
  f->glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
  f->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  f->glClearColor(0, 0, 0, 1);
  f->glClear(GL_COLOR_BUFFER_BIT);
  f->glColorMask(mask[0], mask[1], mask[2], mask[3]);
  f->glClearColor(clear[0], clear[1], clear[2], clear[3]);
  state->PopDrawFramebufferBinding();
  state->Pop();
}

void VtkWidget::setEventInformation(const QPointF& position, Qt::KeyboardModifiers modifiers,
                                    int repeat, const char* keySym, char keyCode) {
  // Qt's y grows downwards, VTK's upwards.
  const int x = scaled(position.x());
  const int y = scaled(height() - position.y()) - 1;
  interactor_->SetEventInformation(x, y, (modifiers & Qt::ControlModifier) ? 1 : 0,
                                   (modifiers & Qt::ShiftModifier) ? 1 : 0, keyCode, repeat,
                                   keySym);
  interactor_->SetAltKey((modifiers & Qt::AltModifier) ? 1 : 0);
}

void VtkWidget::mousePressEvent(QMouseEvent* event) {
  pressPosition_ = event->position().toPoint();
  setEventInformation(event->position(), event->modifiers(),
                      event->type() == QEvent::MouseButtonDblClick ? 1 : 0);
  switch (event->button()) {
    case Qt::LeftButton:
      interactor_->LeftButtonPressEvent();
      break;
    case Qt::MiddleButton:
      interactor_->MiddleButtonPressEvent();
      break;
    case Qt::RightButton:
      interactor_->RightButtonPressEvent();
      break;
    default:
      break;
  }
}

void VtkWidget::mouseReleaseEvent(QMouseEvent* event) {
  setEventInformation(event->position(), event->modifiers());
  switch (event->button()) {
    case Qt::LeftButton: {
      interactor_->LeftButtonReleaseEvent();
      // A click is a press and release at (nearly) one place; a drag rotated the camera.
      if ((event->position().toPoint() - pressPosition_).manhattanLength() <= 3) {
        const int* p = interactor_->GetEventPosition();
        emit clicked(p[0], p[1]);
      }
      break;
    }
    case Qt::MiddleButton:
      interactor_->MiddleButtonReleaseEvent();
      break;
    case Qt::RightButton:
      interactor_->RightButtonReleaseEvent();
      break;
    default:
      break;
  }
}

void VtkWidget::mouseMoveEvent(QMouseEvent* event) {
  setEventInformation(event->position(), event->modifiers());
  interactor_->MouseMoveEvent();
}

void VtkWidget::wheelEvent(QWheelEvent* event) {
  setEventInformation(event->position(), event->modifiers());
  const int delta = event->angleDelta().y();
  if (delta > 0) interactor_->MouseWheelForwardEvent();
  if (delta < 0) interactor_->MouseWheelBackwardEvent();
  event->accept();
}

void VtkWidget::keyPressEvent(QKeyEvent* event) {
  const QPointF cursor = mapFromGlobal(QCursor::pos());
  const QByteArray text = event->text().toLatin1();
  const char code = text.isEmpty() ? 0 : text[0];
  const char* sym = keySymOf(event->key());
  const QByteArray symText = text.left(1);
  setEventInformation(cursor, event->modifiers(), event->isAutoRepeat() ? 1 : 0,
                      sym ? sym : symText.constData(), code);
  interactor_->KeyPressEvent();
  if (code) interactor_->CharEvent();
}

void VtkWidget::keyReleaseEvent(QKeyEvent* event) {
  const QPointF cursor = mapFromGlobal(QCursor::pos());
  const QByteArray text = event->text().toLatin1();
  const char code = text.isEmpty() ? 0 : text[0];
  const char* sym = keySymOf(event->key());
  const QByteArray symText = text.left(1);
  setEventInformation(cursor, event->modifiers(), 0, sym ? sym : symText.constData(), code);
  interactor_->KeyReleaseEvent();
}

void VtkWidget::enterEvent(QEnterEvent* event) {
  setEventInformation(event->position(), Qt::NoModifier);
  interactor_->EnterEvent();
}

void VtkWidget::leaveEvent(QEvent*) {
  interactor_->LeaveEvent();
}

}  // namespace fm::ui
