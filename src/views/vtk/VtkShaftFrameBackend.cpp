/// The offscreen half of ShaftFrameRenderer (ShaftRenderBackend.h): VTK's own offscreen render
/// window with the shaft's actors, drawing one request into an image. Made, used and destroyed on
/// the renderer's thread.
#include "views/ShaftFrameRenderer.h"
#include "views/ShaftRenderBackend.h"
#include "views/vtk/ShaftActors.h"

#include <QtGlobal>

#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <cstring>
#include <memory>

namespace rotortwin::views
{
namespace
{
class VtkShaftFrameBackend final : public ShaftFrameBackend
{
public:
  ~VtkShaftFrameBackend() override { release(); }

  QImage render(const ShaftFrameRequest& r) override
  {
    if (!m_window)
    {
      m_window = vtkSmartPointer<vtkRenderWindow>::New();
      m_window->SetShowWindow(false);
      m_window->SetOffScreenRendering(true);
      m_window->SetMultiSamples(0);
      m_renderer = vtkSmartPointer<vtkRenderer>::New();
      m_renderer->SetBackground(0.93, 0.94, 0.96);
      m_renderer->SetBackground2(0.72, 0.76, 0.82);
      m_renderer->GradientBackgroundOn();
      m_renderer->SetBackgroundAlpha(1.0);
      m_window->AddRenderer(m_renderer);
      m_actors = std::make_unique<ShaftActors>(m_renderer);
    }
    const double aspect = double(r.sizePx.width()) / r.sizePx.height();
    if (r.geometry)
      m_actors->build(*r.geometry);
    m_actors->setTrailsVisible(r.trailsVisible);
    m_actors->setDeflection(r.x, r.y);
    m_actors->setTrails(r.trails);
    m_actors->setLabel(QString());
    const int w = r.sizePx.width(), h = r.sizePx.height();
    m_window->SetSize(w, h);
    // The home view fits what is drawn (the deflected shaft and its trails), the same at every
    // reset. The bounds of freshly built actors are known only once their pipelines ran: a new
    // geometry is rendered once before the camera is fitted.
    if (r.geometry)
      m_window->Render();
    if (r.geometry || r.resetCamera)
      m_actors->resetCamera(aspect, r.extraRadiusM);
    vtkCamera* camera = m_renderer->GetActiveCamera();
    if (r.azimuthDeg != 0.0 || r.elevationDeg != 0.0 || r.zoom != 1.0)
    {
      camera->Azimuth(r.azimuthDeg);
      camera->Elevation(r.elevationDeg);
      camera->OrthogonalizeViewUp();
      if (r.zoom > 0.0)
        camera->Dolly(r.zoom);
    }
    m_renderer->ResetCameraClippingRange();

    m_window->Render();
    vtkNew<vtkUnsignedCharArray> pixels;
    if (m_window->GetRGBACharPixelData(0, 0, w - 1, h - 1, 0, pixels) != 1 ||
        pixels->GetNumberOfTuples() != static_cast<vtkIdType>(w) * h)
      return {};
    // VTK's rows go bottom up; the image's top down.
    QImage image(w, h, QImage::Format_RGBA8888);
    const unsigned char* src = pixels->GetPointer(0);
    for (int row = 0; row < h; ++row)
      std::memcpy(image.scanLine(h - 1 - row),
                  src + static_cast<std::size_t>(row) * w * 4,
                  static_cast<std::size_t>(w) * 4);
    return image;
  }

  std::array<double, 4> projectedBounds(double aspect) const override
  {
    if (!m_actors)
      return { 0.0, 0.0, 0.0, 0.0 };
    return m_actors->projectedBounds(aspect);
  }

  void release() override
  {
    m_actors.reset();
    if (m_window)
      m_window->Finalize();
    m_renderer = nullptr;
    m_window = nullptr;
  }

private:
  vtkSmartPointer<vtkRenderWindow> m_window;
  vtkSmartPointer<vtkRenderer> m_renderer;
  std::unique_ptr<ShaftActors> m_actors;
};
} // namespace
} // namespace rotortwin::views

extern "C" Q_DECL_EXPORT rotortwin::views::ShaftFrameBackend* rotortwin_create_shaft_frame_backend()
{
  return new rotortwin::views::VtkShaftFrameBackend;
}
