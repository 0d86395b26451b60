// vtk_glew.h must come before any Qt OpenGL header (QOpenGLWidget pulls in GL/gl.h).
#include <vtk_glew.h>

#include "views/vtk/VtkOpenGLWidget.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>

#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>

namespace rotortwin::views
{

struct VtkOpenGLWidget::Impl
{
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkGenericRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  bool initialised = false;
};

VtkOpenGLWidget::VtkOpenGLWidget(QWidget* parent)
  : QOpenGLWidget(parent)
  , m_impl(std::make_unique<Impl>())
{
  // Qt owns the context and binds its framebuffer object for paintGL; VTK renders into its own
  // buffers and blits into whatever framebuffer is current.
  m_impl->window->SetOwnContext(false);
  m_impl->window->SetFrameBlitModeToBlitToCurrent();
  m_impl->window->SetReadyForRendering(false);
  m_impl->window->AddRenderer(m_impl->renderer);
  m_impl->renderer->SetBackground(0.93, 0.94, 0.96);
  m_impl->renderer->SetBackground2(0.72, 0.76, 0.82);
  m_impl->renderer->GradientBackgroundOn();
  // The default alpha of 0 would let whatever is behind the widget show through the grab.
  m_impl->renderer->SetBackgroundAlpha(1.0);
  m_impl->interactor->SetRenderWindow(m_impl->window);
  m_impl->interactor->SetInteractorStyle(m_impl->style);
  // The interactor's own Render() calls reach the window while it is not ready for rendering,
  // so they do nothing: every frame is drawn by paintGL after update().
  m_impl->interactor->EnableRenderOff();
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);
  setMinimumSize(200, 150);
}

VtkOpenGLWidget::~VtkOpenGLWidget()
{
  // Release VTK's GL resources while the context still exists.
  if (m_impl->initialised && context())
  {
    makeCurrent();
    m_impl->window->SetIsCurrent(true);
    m_impl->window->ReleaseGraphicsResources(m_impl->window);
    doneCurrent();
  }
}

vtkRenderer* VtkOpenGLWidget::renderer() const
{
  return m_impl->renderer;
}

void VtkOpenGLWidget::resetCamera()
{
  m_impl->renderer->ResetCamera();
  update();
}

void VtkOpenGLWidget::initializeGL()
{
  m_impl->window->SetReadyForRendering(false);
  m_impl->window->SetIsCurrent(true);
  m_impl->window->OpenGLInitContext();
  m_impl->initialised = true;
  const double dpr = devicePixelRatioF();
  const int w = static_cast<int>(width() * dpr);
  const int h = static_cast<int>(height() * dpr);
  m_impl->window->SetSize(w, h);
  m_impl->interactor->SetSize(w, h);
  m_impl->interactor->Initialize();
}

void VtkOpenGLWidget::resizeGL(int w, int h)
{
  const double dpr = devicePixelRatioF();
  const int dw = static_cast<int>(w * dpr);
  const int dh = static_cast<int>(h * dpr);
  m_impl->window->SetSize(dw, dh);
  m_impl->interactor->SetSize(dw, dh);
  m_impl->interactor->ConfigureEvent();
}

void VtkOpenGLWidget::paintGL()
{
  vtkGenericOpenGLRenderWindow* w = m_impl->window;
  w->SetReadyForRendering(true);
  w->SetIsCurrent(true);
  // Qt may have left any GL state behind: make VTK's state cache match the real state.
  vtkOpenGLState* state = w->GetState();
  state->Reset();
  state->Push();
  state->vtkglDepthFunc(GL_LEQUAL);
  const double dpr = devicePixelRatioF();
  const int dw = static_cast<int>(width() * dpr);
  const int dh = static_cast<int>(height() * dpr);
  if (w->GetSize()[0] != dw || w->GetSize()[1] != dh)
  {
    w->SetSize(dw, dh);
    m_impl->interactor->SetSize(dw, dh);
  }
  w->Render();
  state->Pop();
  w->SetReadyForRendering(false);
}

namespace
{
/// Set the interactor's event position in device pixels, y flipped (VTK's origin is bottom left).
void setEventInfo(vtkGenericRenderWindowInteractor* interactor,
                  const QWidget* widget,
                  QPointF positionLogical,
                  Qt::KeyboardModifiers modifiers,
                  char key = 0,
                  const char* keySym = nullptr)
{
  const double dpr = widget->devicePixelRatioF();
  interactor->SetEventInformationFlipY(static_cast<int>(positionLogical.x() * dpr + 0.5),
                                       static_cast<int>(positionLogical.y() * dpr + 0.5),
                                       (modifiers & Qt::ControlModifier) ? 1 : 0,
                                       (modifiers & Qt::ShiftModifier) ? 1 : 0,
                                       key,
                                       0,
                                       keySym);
}

unsigned long pressEventFor(Qt::MouseButton button)
{
  switch (button)
  {
    case Qt::LeftButton:
      return vtkCommand::LeftButtonPressEvent;
    case Qt::MiddleButton:
      return vtkCommand::MiddleButtonPressEvent;
    case Qt::RightButton:
      return vtkCommand::RightButtonPressEvent;
    default:
      return vtkCommand::NoEvent;
  }
}

unsigned long releaseEventFor(Qt::MouseButton button)
{
  switch (button)
  {
    case Qt::LeftButton:
      return vtkCommand::LeftButtonReleaseEvent;
    case Qt::MiddleButton:
      return vtkCommand::MiddleButtonReleaseEvent;
    case Qt::RightButton:
      return vtkCommand::RightButtonReleaseEvent;
    default:
      return vtkCommand::NoEvent;
  }
}
} // namespace

void VtkOpenGLWidget::mousePressEvent(QMouseEvent* event)
{
  const unsigned long id = pressEventFor(event->button());
  if (id == vtkCommand::NoEvent)
    return;
  setEventInfo(m_impl->interactor, this, event->position(), event->modifiers());
  m_impl->interactor->InvokeEvent(id, event);
  event->accept();
  update();
}

void VtkOpenGLWidget::mouseReleaseEvent(QMouseEvent* event)
{
  const unsigned long id = releaseEventFor(event->button());
  if (id == vtkCommand::NoEvent)
    return;
  setEventInfo(m_impl->interactor, this, event->position(), event->modifiers());
  m_impl->interactor->InvokeEvent(id, event);
  event->accept();
  update();
}

void VtkOpenGLWidget::mouseMoveEvent(QMouseEvent* event)
{
  setEventInfo(m_impl->interactor, this, event->position(), event->modifiers());
  m_impl->interactor->InvokeEvent(vtkCommand::MouseMoveEvent, event);
  event->accept();
  update();
}

void VtkOpenGLWidget::wheelEvent(QWheelEvent* event)
{
  const int delta = event->angleDelta().y();
  if (delta == 0)
    return;
  setEventInfo(m_impl->interactor, this, event->position(), event->modifiers());
  m_impl->interactor->InvokeEvent(
    delta > 0 ? vtkCommand::MouseWheelForwardEvent : vtkCommand::MouseWheelBackwardEvent, event);
  event->accept();
  update();
}

void VtkOpenGLWidget::mouseDoubleClickEvent(QMouseEvent* event)
{
  if (event->button() == Qt::LeftButton)
  {
    resetCamera();
    event->accept();
  }
}

void VtkOpenGLWidget::keyPressEvent(QKeyEvent* event)
{
  if (event->key() == Qt::Key_R || event->key() == Qt::Key_Home)
  {
    resetCamera();
    event->accept();
    return;
  }
  QOpenGLWidget::keyPressEvent(event);
}

} // namespace rotortwin::views
