#include "views/ShaftFrameRenderer.h"

#include "views/ShaftActors.h"

#include <QElapsedTimer>
#include <QtGlobal>

#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <cstring>

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace rotortwin::views
{

struct ShaftFrameRenderer::Impl
{
  vtkSmartPointer<vtkRenderWindow> window;
  vtkSmartPointer<vtkRenderer> renderer;
  std::unique_ptr<ShaftActors> actors;
  bool rendered = false;
  bool failed = false;
};

ShaftFrameRenderer::ShaftFrameRenderer()
  : m_impl(std::make_unique<Impl>())
{
}

ShaftFrameRenderer::~ShaftFrameRenderer() = default;

void ShaftFrameRenderer::render(const ShaftFrameRequest& r)
{
  Impl& d = *m_impl;
  if (r.sizePx.width() < 8 || r.sizePx.height() < 8 || d.failed)
    return;
  QElapsedTimer clock;
  clock.start();
  if (!d.window)
  {
    // VTK's render window on Linux is an X11 one (Debian's VTK): without an X display it fails
    // fatally, so it is not made at all (the offscreen platform, a Wayland session without
    // XWayland).
    if (qEnvironmentVariableIsEmpty("DISPLAY"))
    {
      d.failed = true;
      Q_EMIT failed(tr("The 3D view could not be drawn: no OpenGL on this display"));
      return;
    }
    d.window = vtkSmartPointer<vtkRenderWindow>::New();
    d.window->SetShowWindow(false);
    d.window->SetOffScreenRendering(true);
    d.window->SetMultiSamples(0);
    d.renderer = vtkSmartPointer<vtkRenderer>::New();
    d.renderer->SetBackground(0.93, 0.94, 0.96);
    d.renderer->SetBackground2(0.72, 0.76, 0.82);
    d.renderer->GradientBackgroundOn();
    d.renderer->SetBackgroundAlpha(1.0);
    d.window->AddRenderer(d.renderer);
    d.actors = std::make_unique<ShaftActors>(d.renderer);
  }
  const double aspect = double(r.sizePx.width()) / r.sizePx.height();
  if (r.geometry)
  {
    d.actors->build(*r.geometry);
    d.actors->setTrailsVisible(true);
  }
  d.actors->setDeflection(r.x, r.y);
  d.actors->setTrails(r.trails);
  d.actors->setLabel(QString());
  const int w = r.sizePx.width(), h = r.sizePx.height();
  d.window->SetSize(w, h);
  // The home view fits what is drawn (the deflected shaft and its trails), the same at every
  // reset. The bounds of freshly built actors are known only once their pipelines ran: a new
  // geometry is rendered once before the camera is fitted.
  if (r.geometry)
    d.window->Render();
  if (r.geometry || r.resetCamera)
    d.actors->resetCamera(aspect, r.extraRadiusM);
  vtkCamera* camera = d.renderer->GetActiveCamera();
  if (r.azimuthDeg != 0.0 || r.elevationDeg != 0.0 || r.zoom != 1.0)
  {
    camera->Azimuth(r.azimuthDeg);
    camera->Elevation(r.elevationDeg);
    camera->OrthogonalizeViewUp();
    if (r.zoom > 0.0)
      camera->Dolly(r.zoom);
  }
  d.renderer->ResetCameraClippingRange();

  d.window->Render();
  vtkNew<vtkUnsignedCharArray> pixels;
  if (d.window->GetRGBACharPixelData(0, 0, w - 1, h - 1, 0, pixels) != 1 ||
      pixels->GetNumberOfTuples() != static_cast<vtkIdType>(w) * h)
  {
    d.failed = true;
    Q_EMIT failed(tr("The 3D view could not be drawn: no OpenGL on this display"));
    return;
  }
  // VTK's rows go bottom up; the image's top down.
  QImage image(w, h, QImage::Format_RGBA8888);
  const unsigned char* src = pixels->GetPointer(0);
  for (int row = 0; row < h; ++row)
    std::memcpy(image.scanLine(h - 1 - row),
                src + static_cast<std::size_t>(row) * w * 4,
                static_cast<std::size_t>(w) * 4);
  const bool first = !d.rendered;
  d.rendered = true;
  Q_EMIT frameReady(image, clock.nsecsElapsed() * 1e-6, first);
}

void ShaftFrameRenderer::lowerPriority()
{
#ifdef __linux__
  // Linux keeps a nice value per thread, and the threads this one starts (Mesa's llvmpipe
  // rasterisers, made with the first render) inherit it.
  setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), kNice);
#endif
}

void ShaftFrameRenderer::release()
{
  Impl& d = *m_impl;
  d.actors.reset();
  if (d.window)
    d.window->Finalize();
  d.renderer = nullptr;
  d.window = nullptr;
}

} // namespace rotortwin::views
