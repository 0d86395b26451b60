#include "views/ShaftFrameRenderer.h"

#include "views/ShaftRenderBackend.h"

#include <QElapsedTimer>
#include <QtGlobal>

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace rotortwin::views
{

/// The VTK part lives in the module loaded with the first frame (ShaftRenderBackend.h): the
/// program links no VTK library, and the module is loaded on this renderer's thread.
struct ShaftFrameRenderer::Impl
{
  std::unique_ptr<ShaftFrameBackend> backend;
  /// The geometry the backend's actors show, for a backend made again after a failed frame.
  std::optional<ShaftGeometry> geometry;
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
  double ms = 0.0;
  bool first = false;
  const QImage image = draw(r, &ms, &first);
  if (!image.isNull())
    Q_EMIT frameReady(image, ms, first, r.serial);
}

std::array<double, 4> ShaftFrameRenderer::projectedBounds(double aspect) const
{
  if (!m_impl->backend || !m_impl->rendered)
    return { 0.0, 0.0, 0.0, 0.0 };
  return m_impl->backend->projectedBounds(aspect);
}

QImage ShaftFrameRenderer::draw(const ShaftFrameRequest& r, double* renderMs, bool* firstFrame)
{
  Impl& d = *m_impl;
  if (r.sizePx.width() < 8 || r.sizePx.height() < 8 || d.failed)
    return {};
  QElapsedTimer clock;
  clock.start();
  if (!d.backend)
  {
    // VTK's render window on Linux is an X11 one (Debian's VTK): without an X display it fails
    // fatally, so it is not made at all (the offscreen platform, a Wayland session without
    // XWayland).
    if (qEnvironmentVariableIsEmpty("DISPLAY"))
    {
      d.failed = true;
      Q_EMIT failed(tr("The 3D view could not be drawn: no OpenGL on this display"));
      return {};
    }
    QString error;
    d.backend = createShaftFrameBackend(&error);
    if (!d.backend)
    {
      d.failed = true;
      Q_EMIT failed(error);
      return {};
    }
  }
  if (r.geometry)
    d.geometry = r.geometry;
  QImage image = d.backend->render(r);
  if (image.isNull() && d.rendered)
  {
    // A frame failed after others were drawn (the driver did not hand back the image of the
    // new size): OpenGL works here, so the render window is made once more and the frame drawn
    // again, from the home view, before the view gives up.
    d.backend->release();
    QString error;
    d.backend = createShaftFrameBackend(&error);
    if (d.backend)
    {
      ShaftFrameRequest again = r;
      again.geometry = d.geometry;
      again.resetCamera = true;
      again.azimuthDeg = again.elevationDeg = 0.0;
      again.zoom = 1.0;
      image = d.backend->render(again);
    }
  }
  if (image.isNull())
  {
    d.failed = true;
    Q_EMIT failed(d.rendered ? tr("The 3D view could not be drawn at %1 x %2 pixels: the OpenGL "
                                  "driver did not return the image (tried twice)")
                                 .arg(r.sizePx.width())
                                 .arg(r.sizePx.height())
                             : tr("The 3D view could not be drawn: no OpenGL on this display"));
    return {};
  }
  if (firstFrame)
    *firstFrame = !d.rendered;
  d.rendered = true;
  if (renderMs)
    *renderMs = clock.nsecsElapsed() * 1e-6;
  return image;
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
  if (m_impl->backend)
    m_impl->backend->release();
  m_impl->backend.reset();
}

} // namespace rotortwin::views
