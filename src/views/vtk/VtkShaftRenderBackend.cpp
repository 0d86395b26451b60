/// The entry point of the VTK module (ShaftRenderBackend.h): the OpenGL widget with its VTK
/// renderer and the shaft's actors.
#include "views/ShaftRenderBackend.h"
#include "views/vtk/ShaftActors.h"
#include "views/vtk/VtkOpenGLWidget.h"

#include <QtGlobal>

namespace rotortwin::views
{
namespace
{
class VtkShaftRenderBackend final : public ShaftRenderBackend
{
public:
  explicit VtkShaftRenderBackend(QWidget* parent)
    : m_widget(new VtkOpenGLWidget(parent))
    , m_actors(m_widget->renderer())
  {
  }

  QOpenGLWidget* widget() const override { return m_widget; }
  void build(const ShaftGeometry& geometry) override { m_actors.build(geometry); }
  void setDeflection(const std::vector<double>& x, const std::vector<double>& y) override
  {
    m_actors.setDeflection(x, y);
  }
  void setTrails(const std::vector<std::vector<std::array<double, 2>>>& trails) override
  {
    m_actors.setTrails(trails);
  }
  void setTrailsVisible(bool visible) override { m_actors.setTrailsVisible(visible); }
  void setLabel(const QString& text) override { m_actors.setLabel(text); }
  void resetCamera(double aspect, double extraRadiusM) override
  {
    m_actors.resetCamera(aspect, extraRadiusM);
  }
  std::array<double, 4> projectedBounds(double aspect) const override
  {
    return m_actors.projectedBounds(aspect);
  }

private:
  VtkOpenGLWidget* m_widget; ///< owned by its Qt parent
  ShaftActors m_actors;
};
} // namespace
} // namespace rotortwin::views

extern "C" Q_DECL_EXPORT rotortwin::views::ShaftRenderBackend*
rotortwin_create_shaft_render_backend(QWidget* parent)
{
  return new rotortwin::views::VtkShaftRenderBackend(parent);
}
