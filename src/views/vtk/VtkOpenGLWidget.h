#pragma once
/// The one bridge between Qt 6 and VTK 9.1 (Debian's QVTKOpenGLNativeWidget is Qt 5 only): a
/// QOpenGLWidget that owns a vtkGenericOpenGLRenderWindow rendering into the framebuffer object
/// Qt binds for paintGL. VTK does not own the context (SetOwnContext(false)), blits to the current
/// framebuffer, and renders only from paintGL; mouse and key events go to a
/// vtkGenericRenderWindowInteractor in device pixels and end in update().
///
/// The header names no VTK header; vtkRenderer is only forward-declared for the scene code.

#include <QOpenGLWidget>

#include <memory>

class vtkRenderer;

namespace rotortwin::views
{

class VtkOpenGLWidget : public QOpenGLWidget
{
  Q_OBJECT

public:
  explicit VtkOpenGLWidget(QWidget* parent = nullptr);
  ~VtkOpenGLWidget() override;

  /// The renderer the scene adds its actors to (background opaque).
  vtkRenderer* renderer() const;
  /// Fit the camera to the visible actors.
  void resetCamera();

protected:
  void initializeGL() override;
  void paintGL() override;
  void resizeGL(int w, int h) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

} // namespace rotortwin::views
