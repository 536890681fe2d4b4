#pragma once
/// @file VtkWidget.h
/// A Qt6 QOpenGLWidget that hosts a VTK render window. Debian's VTK Qt module is built against
/// Qt5, so FragMesh cannot use QVTKOpenGLNativeWidget: this is the same idea, written for Qt6.
/// VTK renders into its own framebuffer inside Qt's context; paintGL() blits the result into the
/// widget's framebuffer. Qt input events are forwarded to a vtkGenericRenderWindowInteractor with
/// a trackball-camera style.
#include <QOpenGLWidget>

#include <vtkNew.h>
#include <vtkSmartPointer.h>

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkInteractorStyle;
class vtkObject;
class vtkRenderer;

namespace fm::ui {

class VtkWidget : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit VtkWidget(QWidget* parent = nullptr);
  ~VtkWidget() override;

  vtkRenderer* renderer() const;
  vtkGenericOpenGLRenderWindow* renderWindow() const;
  vtkGenericRenderWindowInteractor* interactor() const;
  /// Replaces the trackball-camera style (e.g. by a picking style).
  void setInteractorStyle(vtkInteractorStyle* style);

 signals:
  /// A left click that did not move the camera, in VTK display coordinates (origin bottom left).
  void clicked(int x, int y);

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;

  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void keyReleaseEvent(QKeyEvent* event) override;
  void enterEvent(QEnterEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  void onWindowEvent(vtkObject* caller, unsigned long eventId, void* callData);
  /// Sets the interactor's position, size and modifier keys from a Qt event position.
  void setEventInformation(const QPointF& position, Qt::KeyboardModifiers modifiers, int repeat = 0,
                           const char* keySym = nullptr, char keyCode = 0);
  int scaled(double logical) const;

  vtkNew<vtkGenericOpenGLRenderWindow> window_;
  vtkNew<vtkRenderer> renderer_;
  vtkNew<vtkGenericRenderWindowInteractor> interactor_;
  vtkSmartPointer<vtkInteractorStyle> style_;
  QPoint pressPosition_;
  bool initialized_ = false;
};

}  // namespace fm::ui
